#include <cstdio>
#include <exception>

#include "command.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn::cli {
namespace {

std::vector<Command> commands() {
  return {evolve_command(),  info_command(),           score_command(),         replay_command(),
          render_command(),  body_command(),           analyze_behavior_command(), analyze_clamp_command(),
          analyze_gait_command(), analyze_scripted_command()};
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
  app.add_option("--set", assignments, "Override a config key of the genome's experiment: KEY=VALUE (repeatable)");
}

GenomeRecord GenomeOptions::read() const { return read_genome(path, tasks()); }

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
