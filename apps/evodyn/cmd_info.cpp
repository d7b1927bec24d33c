// evodyn info: what an experiment is (task, parameter and bit counts, GA settings), from a
// config or from the config a genome was evolved under; the keys a config may hold; the tasks.
#include <iostream>

#include "command.hpp"
#include "evodyn/cluster/cluster.hpp"
#include "evodyn/experiment/describe.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn::cli {
namespace {

nlohmann::json describe(const Config& config) {
  nlohmann::json j = describe_experiment(config, tasks());
  j["evaluation"] = {{"mpi_built", cluster_supported()}, {"ranks", job().ranks}};
  return j;
}

std::string dumped(const Value& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v).dump(); }, value);
}

void print_keys(const Schema& schema) {
  for (const auto& spec : schema.keys())
    std::cout << spec.key << " = " << dumped(spec.default_value) << "\n    " << spec.doc << "\n";
}

}  // namespace

Command info_command() {
  return {"info", "Describe an experiment, the config keys, or the tasks", [](CLI::App& app) {
  struct Options {
    ExperimentOptions experiment;
    std::string genome;
    bool json = false, keys = false, list_tasks = false;
  };
  auto options = std::make_shared<Options>();
  options->experiment.add_to(app, false);
  app.add_option("--genome", options->genome, "Describe the experiment a genome file (best.json) was evolved in")
      ->excludes("--config");
  app.add_flag("--json", options->json, "Print as JSON");
  app.add_flag("--keys", options->keys, "List every config key with its default (of --config's task if given)");
  app.add_flag("--tasks", options->list_tasks, "List the task kinds");
  return CommandRun([options] {
    if (options->list_tasks) {
      for (const auto& kind : tasks()) std::cout << kind.name << "  " << kind.summary << "\n";
      return 0;
    }
    const bool described = !options->experiment.config_path.empty() || !options->genome.empty();
    if (options->keys && !described) {
      print_keys(core_schema());
      return 0;
    }
    if (!described) throw Error("info: give --config FILE, --genome FILE, --keys or --tasks");
    Config config = options->genome.empty() ? options->experiment.load() : read_genome(options->genome, tasks()).config;
    if (!options->genome.empty()) options->experiment.apply_overrides(config);
    if (options->keys) {
      print_keys(config.schema());
      return 0;
    }
    const nlohmann::json j = describe(config);
    if (options->json) {
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "task        " << j["task"].get<std::string>() << "\nparameters  " << j["parameters"]
              << "\nbits        " << j["bits"] << "\n";
    for (const auto& p : j["parameter_list"])
      if (p.contains("range"))
        std::cout << "body gene   " << p["name"].get<std::string>() << " in " << p["range"].dump() << ", "
                  << config.get_int("encoding.bits_per_parameter") << " bits\n";
    if (const std::string f = j["fingerprint"]; !f.empty()) std::cout << "fingerprint " << f << "\n";
    std::cout << "evaluation  "
              << (job().ranks > 1 ? std::to_string(job().ranks) + " MPI ranks"
                  : cluster_supported() ? std::string("one process (under mpirun -n K: K ranks)")
                                        : std::string("one process (this build has no MPI)"))
              << "\n";
    for (const auto& [group, section] : {std::pair{"ga", "ga"}, {"encoding", "encoding"}, {"task_settings", "task"}, {"body", "body"}, {"run", "run"}})
      if (j.contains(group))
        for (const auto& [key, value] : j[group].items())
          std::cout << section << "." << key << " = " << value.dump() << "\n";
    for (const auto& key : config.legacy_keys())
      std::cout << "note: " << options->genome << " names no " << key << " (saved before the key existed), so it"
                << " is read as evolved, with " << key << " = " << dumped(*config.schema().find(key)->legacy_value)
                << "\n";
    return 0;
  });
}};
}

}  // namespace evodyn::cli
