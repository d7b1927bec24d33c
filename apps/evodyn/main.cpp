#include <cstdio>
#include <exception>

#include "command.hpp"
#include "evodyn/error.hpp"

namespace evodyn::cli {
namespace {

struct Command {
  std::string name, summary;
  CommandSetup setup;
};

std::vector<Command>& commands() {
  static std::vector<Command> list;
  return list;
}

// Scripts read the last line of stderr: a message from a library (MuJoCo's parser
// writes several lines) is folded into one.
void report(const char* kind, std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  std::fprintf(stderr, "evodyn: %s: %s\n", kind, message.c_str());
}

}  // namespace

CommandRegistrar::CommandRegistrar(std::string name, std::string summary, CommandSetup setup) {
  commands().push_back({std::move(name), std::move(summary), std::move(setup)});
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
  Config config = Config::load_file(config_path);
  apply_overrides(config);
  return config;
}

}  // namespace evodyn::cli

int main(int argc, char** argv) {
  using namespace evodyn::cli;
  CLI::App app{"evodyn: evolve continuous-time recurrent neural network controllers for MuJoCo bodies"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, CommandRun>> runs;
  // A name "parent child" nests: "analyze gait" is `evodyn analyze gait`.
  for (auto& command : commands()) {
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
    runs.emplace_back(sub, command.setup(*sub));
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
  try {
    for (auto& [sub, run] : runs)
      if (sub->parsed()) return run();
  } catch (const evodyn::Error& e) {
    report("error", e.what());
    return 1;
  } catch (const std::exception& e) {
    report("internal error", e.what());
    return 2;
  }
  return 1;
}
