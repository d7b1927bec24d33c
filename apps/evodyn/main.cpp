#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/cluster/cluster.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn::cli {
namespace {

std::vector<Command> commands() {
  return {evolve_command(),  info_command(),           score_command(),         replay_command(),
          render_command(),  body_command(),           analyze_behavior_command(), analyze_clamp_command(),
          analyze_gait_command(), analyze_scripted_command(), analyze_stages_command()};
}

// Scripts read the last line of stderr: a message from a library (MuJoCo's parser
// writes several lines) is folded into one.
void report(const char* kind, std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  std::fprintf(stderr, "evodyn: %s: %s\n", kind, message.c_str());
}

// `evodyn` alone: the commands, one line each, as `git` lists its own.
void print_command_list(const std::vector<Command>& all) {
  std::size_t width = 0;
  for (const auto& command : all) width = std::max(width, command.name.size());
  std::printf("usage: evodyn <command> [options]   (evodyn <command> --help lists its options)\n\ncommands:\n");
  for (const auto& command : all)
    std::printf("  %-*s  %s\n", static_cast<int>(width), command.name.c_str(), command.summary.c_str());
  std::printf("\nevodyn --version prints the version, its commit and the MuJoCo release.\n");
}

// stdout redirected to a file on a full disk fails at the latest when it is flushed: a cut-off
// listing or JSON must not end with status 0.
int with_stdout_written(int status) {
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    report("error", std::string("stdout: cannot write: ") + std::strerror(errno));
    return 1;
  }
  return status;
}

}  // namespace

Job& job() {
  static Job the_job;
  return the_job;
}

const std::map<std::string, IndexedJob>& offered_jobs() {
  static const std::map<std::string, IndexedJob> jobs = {{"gait walk", gait_walk_job}};
  return jobs;
}

std::vector<std::string> run_job(const std::string& name, const std::string& request, std::uint64_t count) {
  if (job().cluster) return job().cluster->map(name, request, count);
  std::vector<std::string> results;
  for (std::uint64_t k = 0; k < count; ++k) {
    throw_if_stop_requested();
    results.push_back(offered_jobs().at(name)(request, k));
  }
  return results;
}

void ExperimentOptions::add_to(CLI::App& app, bool config_required) {
  auto* option = app.add_option("--config", config_path, "Experiment config (TOML), e.g. configs/chemotaxis.toml");
  if (config_required) option->required();
  app.add_option("--set", assignments, "Override a config key: KEY=VALUE (repeatable)");
  app.add_option("--seed", seed, "Run seed (run.seed)");
  app.add_option("--threads", threads, "Evaluation threads, 0 = one per core (run.threads)");
}

void ExperimentOptions::apply_overrides(Config& config) const {
  for (const auto& a : assignments) config.set_from_string(a);
  if (seed) config.set("run.seed", *seed);
  if (threads) config.set("run.threads", *threads);
}

Config ExperimentOptions::load() const {
  Config config = load_experiment(config_path, tasks());
  apply_overrides(config);
  return config;
}

void GenomeOptions::add_to(CLI::App& app, const std::string& model_help) {
  app.add_option("--genome", path, "Genome file (best.json, or one record of structures.json saved alone)")->required();
  app.add_option("--model", model, model_help);
  app.add_option("--task", task,
                 "Play the genome in another task kind's experiment, e.g. a walker genome on the 3-D insect: walker3d "
                 "(keys both kinds know keep their values)");
  app.add_option("--set", assignments, "Override a config key of the genome's experiment: KEY=VALUE (repeatable)");
}

GenomeRecord GenomeOptions::read() const {
  GenomeRecord genome = read_genome(path, tasks());
  if (task.empty()) return genome;
  return genome_for_task(std::move(genome), task, path + " (--task " + task + ")", tasks());
}

void GenomeOptions::apply_overrides(Config& config) const {
  for (const auto& a : assignments) config.set_from_string(a);
  if (!model.empty()) config.set("task.model", model);
}

GenomeRecord GenomeOptions::load() const {
  GenomeRecord genome = read();
  apply_overrides(genome.config);
  return genome;
}

}  // namespace evodyn::cli

namespace evodyn::cli {
namespace {

int run_command_line(int argc, char** argv) {
  const std::vector<Command> all = commands();
  if (argc == 1) {
    print_command_list(all);
    return 1;  // as git: no command is not a success a script should take for one
  }
  CLI::App app{"evodyn: evolve continuous-time recurrent neural network controllers for MuJoCo bodies"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "Print evodyn's version, its commit and the MuJoCo release");
  struct Parsed {
    CLI::App* app;
    std::string name;
    CommandRun run;
  };
  std::vector<Parsed> runs;
  // A name "parent child" nests: "analyze gait" is `evodyn analyze gait`.
  for (const auto& command : all) {
    CLI::App* parent = &app;
    std::string name = command.name;
    if (const auto space = name.find(' '); space != std::string::npos) {
      const std::string group = name.substr(0, space);
      name = name.substr(space + 1);
      parent = nullptr;
      for (CLI::App* existing : app.get_subcommands([](CLI::App*) { return true; }))
        if (existing->get_name() == group) parent = existing;
      if (!parent) {
        parent = app.add_subcommand(group, "Analyses of evolved controllers");
        parent->require_subcommand(1);
      }
    }
    CLI::App* sub = parent->add_subcommand(name, command.summary);
    runs.push_back({sub, command.name, command.setup(*sub)});
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help goes to stdout as CLI11 prints it; a mistake is one line like every other error.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    // CLI11 reports a misspelt command as "A subcommand is required", which hides the typo.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands([&](CLI::App* s) { return s->get_name() == argv[1]; }).empty()) {
      report("error", std::string(argv[1]) + ": unknown command (--help lists them)");
      return e.get_exit_code();
    }
    report("error", std::string(e.what()) + " (--help lists the options)");
    return e.get_exit_code();
  }
  std::string running;
  try {
    for (auto& command : runs)
      if (command.app->parsed()) {
        running = command.name;
        return command.run();
      }
  } catch (const evodyn::StopRequested& stop) {
    // The commands that install the stop handlers check them; `evolve` reports its own stop
    // (where the run can resume), the others (replay, render, score) leave only whole files.
    std::fprintf(stderr, "evodyn: %s stopped by %s before it finished; no file was left half-written\n",
                 running.c_str(), evodyn::signal_name(stop.signal()));
    return evodyn::exit_status_for(stop.signal());
  } catch (const evodyn::Error& e) {
    report("error", e.what());
    return 1;
  } catch (const std::exception& e) {
    report("internal error", e.what());
    return 2;
  }
  return 1;
}

}  // namespace
}  // namespace evodyn::cli

namespace evodyn::cli {
namespace {

// Under mpirun every rank runs this program: rank 0 the command, the others evaluate for it.
int run_in_mpi_job(int argc, char** argv) {
  std::optional<Cluster> cluster;
  try {
    cluster.emplace(argc, argv, tasks());
  } catch (const Error& e) {
    report("error", e.what());
    return 1;
  }
  for (const auto& [name, offered] : offered_jobs()) cluster->offer(name, offered);
  if (cluster->rank() > 0) return cluster->serve();
  job() = {cluster->size(), cluster->evaluators(), &*cluster};
  return with_stdout_written(run_command_line(argc, argv));
}

}  // namespace
}  // namespace evodyn::cli

int main(int argc, char** argv) {
  evodyn::report_writes_past_file_size_limit();
  if (evodyn::started_by_mpi_launcher()) return evodyn::cli::run_in_mpi_job(argc, argv);
  return evodyn::cli::with_stdout_written(evodyn::cli::run_command_line(argc, argv));
}
