#pragma once
// An evolution run: the GA, the task's model with an episode per evaluation worker, and a
// run folder that holds everything the run produces (config.toml, log.csv, dpe.log,
// best.json, structures.json, checkpoint.json, result.json, fitness.png). A run interrupted
// at any point and resumed from its folder ends with the same files as one that
// was never interrupted, and no result depends on the number of threads.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "evodyn/config/config.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"

namespace evodyn {

struct RunProgress {
  const GenerationStats& stats;
  std::int64_t total_trials;
  std::int64_t session_trials;  // evaluations made since this process started or resumed the run
  double session_seconds;
  std::string task_note;  // the task model's progress_note() for this generation (this process's workers)
};

struct RunOptions {
  std::optional<int> threads;  // unset: the config's run.threads
  // > 0: stop after this many generations of this session, resumably (time-sliced jobs).
  std::int64_t pause_after_generations = 0;
  std::function<void(const RunProgress&)> progress;
  std::function<void(const std::string&)> warn;  // non-fatal problems (e.g. a figure that could not be drawn)
  // Recorded in result.json as "build" when not null: which program made the results (the CLI
  // gives its version, commit and MuJoCo release; the run layer knows no MuJoCo).
  nlohmann::json build;
  // Who evaluates (threads in this process, or ranks of an MPI job: cluster/cluster.hpp). No
  // result depends on it.
  EvaluatorFactory evaluators;
};

struct RunSummary {
  std::filesystem::path dir;
  bool finished = false;          // false: paused or stopped, resume to continue
  bool was_already_finished = false;
  int stopped_by = 0;             // the signal whose stop request ended the session (SIGINT, SIGTERM), or 0
  std::string lost_worker;        // not empty: the worker process whose loss stopped the session
  std::int64_t lost_in_generation = 0;
  std::string stop_reason;
  std::int64_t generations = 0;   // unfinished runs: the generations the checkpoint holds, where a resume goes on
  std::int64_t trials = 0;
  double seconds = 0.0;
  double selected_error = 0.0;  // the single noisy draw that made the best genome the best
  std::int64_t chosen_rank = 0;   // rank of best.json among the saved structures (0 = best single draw)
  std::optional<double> rescored_mean, rescored_std;
  std::int64_t rescore_draws = 0;
};

// Starts a run in `dir` (created if missing; must not already hold a run); `catalog` holds the
// config's task kind. A stop request (base/stop_request.hpp) ends the session at the next
// genome or generation boundary; the folder then holds the last checkpoint, as after a pause.
RunSummary start_run(const Config& config, const std::filesystem::path& dir, TaskCatalog catalog,
                     const RunOptions& options);
// Continues the run in `dir` from its checkpoint; a finished run is reported as it ended.
RunSummary resume_run(const std::filesystem::path& dir, TaskCatalog catalog, const RunOptions& options);

// Salt of the re-scoring seeds: stream_seed(run.seed ^ kRescoreSalt, 0, k) never meets an evolution seed's stream.
inline constexpr std::uint64_t kRescoreSalt = 0x5245'5343'4f52'4531ULL;
// Salt of the draws that choose best.json among the final candidates: apart from the
// reporting draws, so the reported re-score is not flattered by the choice.
inline constexpr std::uint64_t kSelectSalt = 0x5345'4c45'4354'3031ULL;

}  // namespace evodyn
