#pragma once
// Subcommands register themselves: each cmd_*.cpp holds one CommandRegistrar whose
// setup adds the subcommand's options and returns the function that runs it.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "evodyn/config.hpp"
#include "evodyn/error.hpp"

namespace evodyn::cli {

using CommandRun = std::function<int()>;
using CommandSetup = std::function<CommandRun(CLI::App&)>;

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string summary, CommandSetup setup);
};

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

}  // namespace evodyn::cli
