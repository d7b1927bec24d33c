#include "evodyn/experiment/describe.hpp"

#include "evodyn/experiment/experiment.hpp"

namespace evodyn {

nlohmann::json describe_experiment(const Config& config, TaskCatalog catalog) {
  const auto model = load_task_model(config, catalog);
  const Encoding encoding = make_encoding(config, model->parameters());
  nlohmann::json j;
  j["task"] = config.task_name();
  j["parameters"] = encoding.param_count();
  j["bits"] = encoding.bit_count();
  j["fingerprint"] = model->fingerprint();
  const nlohmann::json all = config.to_json();
  // "task" holds the task's name; the task's own keys go under "task_settings".
  for (const auto& [key, value] : all.items()) {
    if (key == "task.name") continue;
    const auto dot = key.find('.');
    const std::string section = key.substr(0, dot);
    j[section == "task" ? "task_settings" : section][key.substr(dot + 1)] = value;
  }
  nlohmann::json names = nlohmann::json::array();
  for (const auto& p : encoding.params()) {
    nlohmann::json entry = {{"name", p.name}, {"kind", to_string(p.kind)}};
    if (p.range) entry["range"] = {p.range->lo, p.range->hi};
    names.push_back(std::move(entry));
  }
  j["parameter_list"] = names;
  // A genome saved before a key existed was evolved under the key's legacy value.
  if (!config.legacy_keys().empty()) j["legacy_keys"] = config.legacy_keys();
  return j;
}

}  // namespace evodyn
