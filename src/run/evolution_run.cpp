#include <algorithm>
#include <chrono>
#include <cmath>

#include "evodyn/base/error.hpp"
#include "evodyn/base/json_integer.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/config/config_toml.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/run/checkpoint.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "evodyn/run/run_folder.hpp"
#include "evodyn/run/run_lock.hpp"
#include "evodyn/run/run_outputs.hpp"
#include "evodyn/run/start_genome.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The GA draws from its own stream, apart from every evaluation's stream_seed(run.seed, g, i).
constexpr std::uint64_t kGaSalt = 0x4741'5543'5344'3134ULL;

class EvolutionRun {
 public:
  EvolutionRun(const Config& config, fs::path dir, TaskCatalog catalog, const RunOptions& options)
      : config_(config),
        dir_(std::move(dir)),
        catalog_(catalog),
        options_(options),
        model_(load_task_model(config_, catalog_)),
        fingerprint_(model_->fingerprint()),
        ga_(ga_settings(config_), make_encoding(config_, model_->parameters()),
            mix64(static_cast<std::uint64_t>(config_.get_int("run.seed")) ^ kGaSalt)),
        threads_(options.threads.value_or(static_cast<int>(config_.get_int("run.threads")))),
        evaluator_(make_evaluator(options.evaluators, config_, model_, threads_)),
        session_start_(Clock::now()) {}

  void restore(const Checkpoint& checkpoint, const fs::path& source) {
    // Continuing on an edited body would splice two experiments into one run's history.
    if (!checkpoint.fingerprint.empty() && checkpoint.fingerprint != fingerprint_)
      throw Error(source.string() + ": the files this run reads (" + files_read_text(config_) +
                  ") changed since it started (fingerprint " + checkpoint.fingerprint + ", now " + fingerprint_ +
                  "); restore them, or start a new run");
    try {
      ga_.restore_state(checkpoint.ga_state);
    } catch (const Error& e) {
      throw Error(source.string() + ": corrupt checkpoint: " + e.what());
    } catch (const std::exception& e) {
      throw Error(source.string() + ": corrupt checkpoint: GA state: " + e.what());
    }
    history_ = checkpoint.history;
    checkpointed_generations_ = history_.size();
    zooms_ = checkpoint.zooms;
    lineage_ = checkpoint.lineage;
    earlier_seconds_ = checkpoint.seconds;
  }

  // run.from: the population starts around a saved genome rather than at random.
  // Returns the genome file's text, for the run folder's own copy.
  std::string start_around_saved_genome() {
    StartGenome start = read_start_genome(config_.get_string("run.from"), ga_.encoding(), config_, catalog_);
    ga_.start_around(start.bits, start.intervals, config_.get_double("run.from_flip_rate"));
    return std::move(start.text);
  }

  void write_initial_files() {
    write_file_atomically(dir_ / "config.toml", config_to_toml(config_));
    write_file_atomically(dir_ / "log.csv", log_csv(history_));
    write_file_atomically(dir_ / "dpe.log", dpe_log(zooms_));
    write_file_atomically(dir_ / "lineage.csv", lineage_csv(parameter_names(), lineage_));
    save_checkpoint(false, nullptr);
  }

  RunSummary run() {
    try {
      return run_generations();
    } catch (const StopRequested& stop) {
      // Whatever the session did after its last checkpoint is dropped: a resume redoes it identically.
      RunSummary s = summary(false);
      s.stopped_by = stop.signal();
      return s;
    } catch (const WorkerLost& lost) {
      RunSummary s = summary(false);
      s.lost_worker = lost.what();
      s.lost_in_generation = ga_.generation();
      return s;
    }
  }

 private:
  RunSummary run_generations() {
    for (std::int64_t session_generations = 1;; ++session_generations) {
      evaluate_generation();
      history_.push_back({ga_.stats(), elapsed()});
      lineage_.push_back(generation_best());
      if (options_.progress)
        options_.progress({ga_.stats(), ga_.settings().total_trials, session_trials_, session_seconds(),
                           model_->progress_note()});
      write_file_atomically(dir_ / "log.csv", log_csv(history_));
      write_file_atomically(dir_ / "lineage.csv", lineage_csv(parameter_names(), lineage_));
      // Each write is synced to disk; best.json only changes with a new best.
      if (history_.size() == 1 || ga_.stats().best_ever != history_[history_.size() - 2].stats.best_ever)
        write_genome(dir_ / "best.json", best_record());
      if (ga_.finished()) return finish();

      const std::vector<DpeZoom> zooms = ga_.advance();
      if (!zooms.empty()) {
        zooms_.insert(zooms_.end(), zooms.begin(), zooms.end());
        write_file_atomically(dir_ / "dpe.log", dpe_log(zooms_));
      }
      save_checkpoint(false, nullptr);
      throw_if_stop_requested();
      if (options_.pause_after_generations > 0 && session_generations >= options_.pause_after_generations) {
        write_structures(dir_ / "structures.json", ga_, genome_config());
        return summary(false);
      }
    }
  }

  void evaluate_generation() {
    const std::vector<std::size_t> indices = ga_.needs_evaluation();
    const auto run_seed = static_cast<std::uint64_t>(config_.get_int("run.seed"));
    const auto generation = static_cast<std::uint64_t>(ga_.generation());
    params_.resize(indices.size());
    seeds_.resize(indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) {
      params_[k].resize(ga_.encoding().param_count());
      ga_.encoding().decode_into(ga_.population()[indices[k]], params_[k]);
      seeds_[k] = stream_seed(run_seed, generation, indices[k]);
    }
    const BatchResult result = evaluator_->evaluate(params_, seeds_);
    // JSON has no NaN or infinity: a non-finite error would make the checkpoint unreadable.
    for (std::size_t k = 0; k < indices.size(); ++k)
      if (!std::isfinite(result.errors[k]))
        throw Error("task '" + config_.task_name() + "' returned a non-finite error (" +
                    std::to_string(result.errors[k]) + ") for genome " + std::to_string(indices[k]) +
                    " of generation " + std::to_string(generation));
    ga_.record(indices, result.errors, static_cast<std::int64_t>(result.diverged));
    session_trials_ += static_cast<std::int64_t>(indices.size());
  }

  std::vector<std::string> parameter_names() const {
    std::vector<std::string> names;
    for (const auto& spec : ga_.encoding().params()) names.push_back(spec.name);
    return names;
  }

  // The generation's best genome, decoded before DPE can zoom its intervals.
  LineageEntry generation_best() const {
    const auto errors = ga_.errors();
    const auto best = static_cast<std::size_t>(std::min_element(errors.begin(), errors.end()) - errors.begin());
    return {ga_.generation(), errors[best], ga_.encoding().decode(ga_.population()[best])};
  }

  // The best single draw of a noisy search is mostly luck: re-score the best few saved
  // structures over fresh draws and keep the one with the lowest mean.
  std::size_t choose_final(Evaluator& scoring, std::vector<double>& means) const {
    const auto& saved = ga_.saved_structures();
    const auto count = std::min<std::size_t>(saved.size(), static_cast<std::size_t>(config_.get_int("run.final_candidates")));
    if (count <= 1) return 0;
    const auto seed = static_cast<std::uint64_t>(config_.get_int("run.seed")) ^ kSelectSalt;
    const auto draws = config_.get_int("run.selection_draws");
    std::size_t chosen = 0;
    for (std::size_t k = 0; k < count; ++k) {
      means.push_back(rescore(scoring, saved[k].parameters, seed, draws).mean);
      if (means[k] < means[chosen]) chosen = k;
    }
    return chosen;
  }

  RunSummary finish() {
    RunSummary s = summary(true);
    // Candidates are chosen and re-scored as `evodyn score` judges a genome: with the
    // evolution-only keys (such as trial-length jitter) at their scoring values.
    // The scoring model shares the compiled body with the evolution's (sim's shared models).
    const Config scoring_config = config_.for_scoring();
    const auto scoring =
        make_evaluator(options_.evaluators, scoring_config, load_task_model(scoring_config, catalog_), threads_);
    std::vector<double> candidate_means;
    const std::size_t chosen = choose_final(*scoring, candidate_means);
    GenomeRecord best = ga_.saved_structures().empty()
                            ? best_record()
                            : genome_record(ga_.saved_structures()[chosen], ga_.encoding(), genome_config());
    s.selected_error = best.error;
    s.chosen_rank = static_cast<std::int64_t>(chosen);
    const auto draws = config_.get_int("run.rescore_draws");
    nlohmann::json rescored = nullptr;
    if (draws > 0) {
      const auto seed = static_cast<std::uint64_t>(config_.get_int("run.seed")) ^ kRescoreSalt;
      const Rescore r = rescore(*scoring, best.parameters, seed, draws);
      best.rescored_mean = s.rescored_mean = r.mean;
      best.rescored_std = s.rescored_std = r.std;
      best.rescore_draws = s.rescore_draws = draws;
      rescored = {{"mean", r.mean}, {"std", r.std}, {"draws", draws}, {"diverged", r.diverged}};
    }
    write_genome(dir_ / "best.json", best);
    write_structures(dir_ / "structures.json", ga_, genome_config());
    std::string figure = "fitness.png";
    try {
      save_error_figure(dir_ / "fitness.png", history_, config_.task_name());
    } catch (const Error& e) {
      figure = std::string("not drawn: ") + e.what();
      if (options_.warn) options_.warn(figure);
    }
    s.seconds = elapsed();
    nlohmann::json result = {{"stop_reason", s.stop_reason}, {"generations", s.generations},
                             {"trials", s.trials}, {"seconds", s.seconds}, {"threads", evaluator_->workers()},
                             {"best", {{"selected_fitness", s.selected_error},
                                       {"best_single_draw", ga_.best_ever().error},
                                       {"chosen_rank", s.chosen_rank},
                                       {"candidate_means", candidate_means},
                                       {"generation", best.generation}, {"rescored", rescored}}},
                             {"figure", figure}};
    if (!options_.build.is_null()) result["build"] = options_.build;
    save_checkpoint(true, result);
    write_file_atomically(dir_ / "result.json", result.dump(2) + "\n");
    return s;
  }

  RunSummary summary(bool finished) const {
    RunSummary s;
    s.dir = dir_;
    s.finished = finished;
    s.stop_reason = finished ? ga_.stop_reason() : "paused";
    // An unfinished run is where its checkpoint is: the generations after it are redone on resume.
    const std::size_t generations = finished ? history_.size() : checkpointed_generations_;
    s.generations = static_cast<std::int64_t>(generations);
    s.trials = generations == 0 ? 0 : history_[generations - 1].stats.trials;
    s.seconds = elapsed();
    // A session stopped inside generation 0 has evaluated no genome to speak of.
    if (generations > 0) s.selected_error = ga_.best_ever().error;
    return s;
  }

  // run.threads does not change any result, so genome files record it as 0 and
  // are identical whatever the run used.
  Config genome_config() const {
    Config c = config_;
    c.set("run.threads", std::int64_t{0});
    return c;
  }

  GenomeRecord best_record() const { return genome_record(ga_.best_ever(), ga_.encoding(), genome_config()); }

  void save_checkpoint(bool finished, const nlohmann::json& result) {
    Checkpoint c{config_.to_json(), ga_.save_state(), history_, zooms_, elapsed(), finished, result};
    c.fingerprint = fingerprint_;
    c.lineage = lineage_;
    write_checkpoint(dir_ / "checkpoint.json", c);
    checkpointed_generations_ = history_.size();
  }

  double session_seconds() const { return std::chrono::duration<double>(Clock::now() - session_start_).count(); }
  double elapsed() const { return earlier_seconds_ + session_seconds(); }

  Config config_;
  fs::path dir_;
  TaskCatalog catalog_;
  RunOptions options_;
  TaskModelPtr model_;
  std::string fingerprint_;
  GeneticAlgorithm ga_;
  int threads_;
  std::unique_ptr<Evaluator> evaluator_;
  std::vector<LogRow> history_;
  std::size_t checkpointed_generations_ = 0;  // rows of history_ the checkpoint on disk holds
  std::vector<DpeZoom> zooms_;
  std::vector<LineageEntry> lineage_;
  double earlier_seconds_ = 0.0;
  Clock::time_point session_start_;
  std::int64_t session_trials_ = 0;
  std::vector<std::vector<double>> params_;
  std::vector<std::uint64_t> seeds_;
};

RunSummary summary_of_finished(const Checkpoint& c, const fs::path& dir, const fs::path& source) {
  RunSummary s;
  s.dir = dir;
  s.finished = s.was_already_finished = true;
  try {
    const nlohmann::json& r = c.result;
    s.stop_reason = r.at("stop_reason").get<std::string>();
    s.generations = json_integer<std::int64_t>(r.at("generations"));
    s.trials = json_integer<std::int64_t>(r.at("trials"));
    s.seconds = r.at("seconds").get<double>();
    s.selected_error = r.at("best").at("selected_fitness").get<double>();
    if (const auto& best = r.at("best"); best.contains("chosen_rank"))
      s.chosen_rank = json_integer<std::int64_t>(best.at("chosen_rank"));
    if (const auto& rescored = r.at("best").at("rescored"); !rescored.is_null()) {
      s.rescored_mean = rescored.at("mean").get<double>();
      s.rescored_std = rescored.at("std").get<double>();
      s.rescore_draws = json_integer<std::int64_t>(rescored.at("draws"));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(source.string() + ": corrupt checkpoint: result: " + e.what());
  }
  return s;
}

}  // namespace

RunSummary start_run(const Config& config, const fs::path& dir, TaskCatalog catalog, const RunOptions& options) {
  check_new_run_folder(dir);
  EvolutionRun run(config, dir, catalog, options);  // a bad task config fails here, before the folder exists
  const bool from_genome = !config.get_string("run.from").empty();
  const std::string from_text = from_genome ? run.start_around_saved_genome() : std::string();
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw Error(dir.string() + ": cannot create the run folder: " + error.message());
  const RunFolderLock held(dir);
  check_new_run_folder(dir);  // again, held: a second start that got here first must not be mixed with
  // The run's own copy of where it started: the file named may change or go after the run began.
  if (from_genome) write_file_atomically(dir / "from.json", from_text);
  run.write_initial_files();
  return run.run();
}

RunSummary resume_run(const fs::path& dir, TaskCatalog catalog, const RunOptions& options) {
  const fs::path source = dir / "checkpoint.json";
  if (const Checkpoint seen = read_checkpoint(source); seen.finished) return summary_of_finished(seen, dir, source);
  const RunFolderLock held(dir);
  // Read again while held: a process that has just let the folder go may have moved the run on.
  const Checkpoint checkpoint = read_checkpoint(source);
  if (checkpoint.finished) return summary_of_finished(checkpoint, dir, source);
  const Config config = experiment_from_json(checkpoint.config, source.string(), catalog);
  EvolutionRun run(config, dir, catalog, options);
  run.restore(checkpoint, source);
  return run.run();
}

}  // namespace evodyn
