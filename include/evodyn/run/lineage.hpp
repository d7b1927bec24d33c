#pragma once
// The best genome of every generation, decoded with the intervals it was evaluated in: the record
// `evodyn analyze stages` replays to tell a run's evolutionary stages apart by what its walkers
// do, not by bands of the error curve. Kept in the checkpoint (so a resumed run's lineage is
// whole) and written as DIR/lineage.csv.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace evodyn {

struct LineageEntry {
  std::int64_t generation = 0;
  double error = 0.0;              // its single draw in that generation
  std::vector<double> parameters;  // decoded, in genome order
};

// Header "generation,error,<parameter names>", then one row per entry.
std::string lineage_csv(const std::vector<std::string>& names, const std::vector<LineageEntry>& lineage);
nlohmann::json to_json(const std::vector<LineageEntry>& lineage);
// Throws nlohmann::json::exception on a malformed list (the checkpoint reader names the file).
std::vector<LineageEntry> lineage_from_json(const nlohmann::json& j);

}  // namespace evodyn
