#pragma once
// Genome files for the tests that play one back, written as a run writes best.json.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/genome_file.hpp"
#include "support/experiments.hpp"

namespace evodyn::testing {

inline std::filesystem::path write_genome_file(const std::filesystem::path& path, const GenomeRecord& record) {
  write_file_atomically(path, genome_to_json(record).dump());
  return path;
}

// bits may be empty (a genome file without its bit string); parameters are the decoded values.
inline std::filesystem::path write_genome_file(const std::filesystem::path& path, const Config& config,
                                               const std::vector<double>& parameters, Bits bits = {}) {
  return write_genome_file(path, GenomeRecord{config, std::move(bits), parameters});
}

// A genome of uniformly random bits (drawn from `seed`), decoded on the config's encoding.
inline GenomeRecord random_genome(const Config& config, std::uint64_t seed) {
  const Encoding encoding = make_encoding(config, find_task_kind(test_tasks(), config.task_name()).parameters(config));
  Rng rng(seed);
  Bits bits(encoding.bit_count());
  for (auto& b : bits) b = rng.bit();
  std::vector<std::string> names;
  for (const auto& p : encoding.params()) names.push_back(p.name);
  return GenomeRecord{config, bits, encoding.decode(bits), names, encoding.intervals()};
}

}  // namespace evodyn::testing
