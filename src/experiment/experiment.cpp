#include "evodyn/experiment/experiment.hpp"

#include "choices.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/config/json_text.hpp"

namespace evodyn {
namespace {

Interval interval_from(const Config& config, const std::string& key) {
  const auto& v = config.get_list(key);
  if (v.size() != 2 || !(v[0] < v[1]))
    throw Error(config.source() + ": " + key + ": must be [lo, hi] with lo < hi");
  return {v[0], v[1]};
}

void check_against_architecture(const GenomeRecord& genome, const std::string& source, TaskCatalog catalog) {
  const auto& kind = find_task_kind(catalog, genome.config.task_name());
  const std::size_t expected = kind.parameters(genome.config).size();
  if (genome.parameters.size() != expected)
    throw Error(source + ": genome has " + std::to_string(genome.parameters.size()) + " parameters, task '" +
                genome.config.task_name() + "' needs " + std::to_string(expected));
  const std::size_t expected_bits =
      expected * static_cast<std::size_t>(genome.config.get_int("encoding.bits_per_parameter"));
  if (!genome.bits.empty() && genome.bits.size() != expected_bits)
    throw Error(source + ": genome has " + std::to_string(genome.bits.size()) + " bits, the architecture needs " +
                std::to_string(expected_bits));
}

}  // namespace

SchemaFor experiment_schemas(TaskCatalog catalog) {
  return [catalog](const std::string& task_name) {
    Schema schema = core_schema();
    const TaskKind& kind = find_task_kind(catalog, task_name);
    if (kind.declare_keys) kind.declare_keys(schema);
    return schema;
  };
}

Config load_experiment(const std::string& path, TaskCatalog catalog) {
  return Config::load_file(path, experiment_schemas(catalog));
}

Config experiment_from_toml(const std::string& text, const std::string& source, TaskCatalog catalog) {
  return Config::from_toml_string(text, source, experiment_schemas(catalog));
}

Config experiment_from_json(const nlohmann::json& j, const std::string& source, TaskCatalog catalog) {
  return Config::from_json(j, source, experiment_schemas(catalog));
}

Config experiment_defaults(const std::string& task_name, TaskCatalog catalog) {
  return Config::defaults(task_name, experiment_schemas(catalog));
}

Encoding make_encoding(const Config& config, const std::vector<ParamSpec>& parameters) {
  KindRanges ranges;
  ranges.time_constant = interval_from(config, "encoding.time_constant_range");
  ranges.threshold = interval_from(config, "encoding.threshold_range");
  ranges.weight = interval_from(config, "encoding.weight_range");
  ranges.input_weight = interval_from(config, "encoding.input_weight_range");
  return Encoding(parameters, static_cast<int>(config.get_int("encoding.bits_per_parameter")), ranges,
                  choices::value_of(choices::kGrids, config, "encoding.grid"));
}

void switch_sensors_off(Config& config, const std::string& option) {
  if (!config.schema().find("task.sensors"))
    throw Error(option + ": task '" + config.task_name() + "' has no task.sensors key to switch off");
  config.set("task.sensors", std::string("off"));
}

TaskModelPtr load_task_model(const Config& config, TaskCatalog catalog) {
  return find_task_kind(catalog, config.task_name()).load(config);
}

std::string files_read_text(const Config& config) {
  std::string names;
  for (const char* key : {"task.model", "task.leg_controller"}) {
    if (!config.schema().find(key) || config.get_string(key).empty()) continue;
    names += (names.empty() ? "" : ", ") + std::string(key) + " = " + config.get_string(key);
  }
  return names.empty() ? "the task's files" : names;
}

GenomeRecord genome_from_json(const nlohmann::json& j, const std::string& source, TaskCatalog catalog) {
  GenomeRecord genome = parse_genome(j, source, experiment_schemas(catalog));
  check_against_architecture(genome, source, catalog);
  return genome;
}

GenomeRecord genome_for_task(GenomeRecord genome, const std::string& task_name, const std::string& source,
                             TaskCatalog catalog) {
  const Schema schema = experiment_schemas(catalog)(task_name);
  const nlohmann::json saved = genome.config.to_json();
  nlohmann::json kept = nlohmann::json::object();
  for (const auto& [key, value] : saved.items())
    if (key != "task.model" && schema.find(key)) kept[key] = value;
  kept["task.name"] = task_name;
  genome.config = experiment_from_json(kept, source, catalog);
  check_against_architecture(genome, source, catalog);
  return genome;
}

GenomeRecord parse_genome(const std::string& text, const std::filesystem::path& path, TaskCatalog catalog) {
  return genome_from_json(parse_json_text(text, path.string() + ": "), path.string(), catalog);
}

GenomeRecord read_genome(const std::filesystem::path& path, TaskCatalog catalog) {
  return parse_genome(read_file(path), path, catalog);
}

}  // namespace evodyn
