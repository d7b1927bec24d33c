#include "evodyn/io/genome_file.hpp"

#include "evodyn/base/read_file.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/base/json_integer.hpp"
#include "evodyn/config/json_text.hpp"

namespace evodyn {

std::string bits_to_string(const Bits& bits) {
  std::string s;
  s.reserve(bits.size());
  for (auto b : bits) s.push_back(b ? '1' : '0');
  return s;
}

nlohmann::json genome_to_json(const GenomeRecord& r) {
  nlohmann::json j;
  j["fitness"] = r.error;
  if (r.rescored_mean) {
    j["rescored"] = {{"mean", *r.rescored_mean}, {"std", r.rescored_std.value_or(0.0)},
                     {"draws", r.rescore_draws}};
  }
  j["generation"] = r.generation;
  j["bits"] = bits_to_string(r.bits);
  j["parameters"] = r.parameters;
  j["parameter_names"] = r.names;
  nlohmann::json intervals = nlohmann::json::array();
  for (const auto& i : r.intervals) intervals.push_back({i.lo, i.hi});
  j["intervals"] = intervals;
  j["config"] = r.config.to_json();
  return j;
}

GenomeRecord parse_genome(const nlohmann::json& j, const std::string& source, const SchemaFor& schema_for) {
  auto fail = [&](const std::string& why) -> GenomeRecord { throw Error(source + ": " + why); };
  if (!j.is_object()) return fail("not a genome file (expected a JSON object)");
  if (!j.contains("config")) return fail("missing 'config'");
  if (!j.contains("parameters") || !j["parameters"].is_array()) return fail("missing 'parameters' list");
  GenomeRecord r{Config::from_json(j["config"], source, schema_for)};
  try {
    r.parameters = j["parameters"].get<std::vector<double>>();
    if (j.contains("fitness")) r.error = j["fitness"].get<double>();
    if (j.contains("generation")) r.generation = json_integer<std::int64_t>(j["generation"]);
    if (j.contains("parameter_names")) r.names = j["parameter_names"].get<std::vector<std::string>>();
    if (j.contains("bits")) {
      for (char c : j["bits"].get<std::string>()) {
        if (c != '0' && c != '1') return fail("'bits' may hold only 0 and 1");
        r.bits.push_back(c == '1');
      }
    }
    if (j.contains("intervals"))
      for (const auto& pair : j["intervals"]) r.intervals.push_back({pair.at(0).get<double>(), pair.at(1).get<double>()});
    if (j.contains("rescored")) {
      r.rescored_mean = j["rescored"].at("mean").get<double>();
      r.rescored_std = j["rescored"].at("std").get<double>();
      r.rescore_draws = json_integer<std::int64_t>(j["rescored"].at("draws"));
    }
  } catch (const nlohmann::json::exception& e) {
    return fail(std::string("malformed field: ") + e.what());
  }
  return r;
}

nlohmann::json parse_json_file(const std::filesystem::path& path) {
  return parse_json_text(read_file(path), path.string() + ": ");
}

}  // namespace evodyn
