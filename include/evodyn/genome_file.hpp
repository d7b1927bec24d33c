#pragma once
// A saved genome (best.json and the saved structures): the experiment's full
// config, the bit string, the decoded parameters with their names and the DPE
// intervals that decoded them, and its scores. Replay, render and analysis read
// the parameters, so a genome plays back exactly as it was scored.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "evodyn/config.hpp"
#include "evodyn/encoding.hpp"

namespace evodyn {

struct GenomeRecord {
  Config config;
  Bits bits;
  std::vector<double> parameters;
  std::vector<std::string> names;
  std::vector<Interval> intervals;
  double fitness = 0.0;                  // the single noisy draw that selected it
  std::optional<double> rescored_mean;   // mean over fresh draws, when re-scored
  std::optional<double> rescored_std;
  std::int64_t rescore_draws = 0;
  std::int64_t generation = 0;
};

nlohmann::json genome_to_json(const GenomeRecord& record);
std::string bits_to_string(const Bits& bits);
// Parses and checks a genome file: the config must be valid and the parameter
// count must match the task's architecture. Errors name the file.
GenomeRecord read_genome_file(const std::filesystem::path& path);
GenomeRecord genome_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace evodyn
