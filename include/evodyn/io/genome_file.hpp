#pragma once
// A saved genome (best.json and the saved structures): the experiment's full
// config, the bit string, the decoded parameters with their names and the DPE
// intervals that decoded them, and its scores. Replay, render and analysis read
// the parameters, so a genome plays back exactly as it was scored.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "evodyn/config/config.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn {

struct GenomeRecord {
  Config config;
  Bits bits;
  std::vector<double> parameters;
  std::vector<std::string> names;
  std::vector<Interval> intervals;
  double error = 0.0;                  // the single noisy draw that selected it
  std::optional<double> rescored_mean;   // mean over fresh draws, when re-scored
  std::optional<double> rescored_std;
  std::int64_t rescore_draws = 0;
  std::int64_t generation = 0;
};

nlohmann::json genome_to_json(const GenomeRecord& record);
std::string bits_to_string(const Bits& bits);
// Parses a genome; its config must be valid under the schema its task names. The architecture
// check (parameter and bit counts) needs the task: experiment/experiment.hpp's read_genome.
// Errors name `source`.
GenomeRecord parse_genome(const nlohmann::json& j, const std::string& source, const SchemaFor& schema_for);
// A JSON file, or an Error naming it and the byte where the JSON breaks.
nlohmann::json parse_json_file(const std::filesystem::path& path);

}  // namespace evodyn
