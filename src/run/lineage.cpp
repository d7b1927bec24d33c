#include "evodyn/run/lineage.hpp"

#include "evodyn/base/json_integer.hpp"
#include "evodyn/base/number_format.hpp"

namespace evodyn {

std::string lineage_csv(const std::vector<std::string>& names, const std::vector<LineageEntry>& lineage) {
  std::string csv = "generation,error";
  for (const auto& name : names) csv += "," + name;
  csv += "\n";
  for (const auto& entry : lineage) {
    csv += std::to_string(entry.generation) + "," + format_shortest(entry.error);
    for (double p : entry.parameters) csv += "," + format_shortest(p);
    csv += "\n";
  }
  return csv;
}

nlohmann::json to_json(const std::vector<LineageEntry>& lineage) {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& entry : lineage)
    all.push_back({{"generation", entry.generation}, {"error", entry.error}, {"parameters", entry.parameters}});
  return all;
}

std::vector<LineageEntry> lineage_from_json(const nlohmann::json& j) {
  std::vector<LineageEntry> lineage;
  for (const auto& e : j.get_ref<const nlohmann::json::array_t&>())
    lineage.push_back({json_integer<std::int64_t>(e.at("generation")), e.at("error").get<double>(),
                       e.at("parameters").get<std::vector<double>>()});
  return lineage;
}

}  // namespace evodyn
