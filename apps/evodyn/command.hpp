#pragma once
// A subcommand is a function that adds its options to a CLI11 app and returns the function that
// runs it; main.cpp lists every subcommand explicitly.
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "evodyn/base/error.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/cluster/cluster.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/sim/build_identity.hpp"
#include "evodyn/tasks/task_list.hpp"

namespace evodyn::cli {

using CommandRun = std::function<int()>;
using CommandSetup = std::function<CommandRun(CLI::App&)>;

struct Command {
  std::string name;  // "parent child" nests: "analyze gait" is `evodyn analyze gait`
  std::string summary;
  CommandSetup setup;
};

Command evolve_command();
Command info_command();
Command score_command();
Command replay_command();
Command render_command();
Command body_command();
Command analyze_behavior_command();
Command analyze_clamp_command();
Command analyze_gait_command();
Command analyze_scripted_command();
Command analyze_stages_command();

// The processes evaluating for this command: this one alone, or the ranks of an MPI job
// (set by main before a command runs).
struct Job {
  int ranks = 1;
  EvaluatorFactory evaluators;  // empty: threads of this process
  Cluster* cluster = nullptr;   // the MPI job, if there is one
};
Job& job();

// The jobs every rank offers (cluster/cluster.hpp's IndexedJob), by name.
const std::map<std::string, IndexedJob>& offered_jobs();
// job(request, k) for k = 0 .. count - 1: over the MPI job's ranks, or here.
std::vector<std::string> run_job(const std::string& name, const std::string& request, std::uint64_t count);
// "gait walk": walk k + 1 of an `analyze gait` request, as gait JSON (cmd_analyze_gait.cpp).
std::string gait_walk_job(const std::string& request, std::uint64_t index);

// The tasks the CLI offers.
inline TaskCatalog tasks() { return shipped_task_kinds(); }

// The options that pick an experiment: --config FILE, --set KEY=VALUE..., --seed, --threads.
struct ExperimentOptions {
  std::string config_path;
  std::vector<std::string> assignments;
  std::optional<std::int64_t> seed;
  std::optional<std::int64_t> threads;
  void add_to(CLI::App& app, bool config_required);
  // Applies --set, --seed and --threads to a config read from a file or a genome.
  void apply_overrides(Config& config) const;
  Config load() const;
};

// The options that pick a saved genome and the experiment it is played in: --genome FILE,
// --model MJCF (sets task.model), --set KEY=VALUE...
struct GenomeOptions {
  std::string path, model, task;
  std::vector<std::string> assignments;
  void add_to(CLI::App& app, const std::string& model_help = "Swap the body: another MJCF file (sets task.model)");
  // The genome as saved (with --task, in that task kind's experiment), checked against its
  // task's architecture.
  GenomeRecord read() const;
  // Applies --set, then --model.
  void apply_overrides(Config& config) const;
  // read() with the overrides applied to its config.
  GenomeRecord load() const;
};

}  // namespace evodyn::cli
