#pragma once
// Writes a genome file as a run would (best.json's format) for the tests that play one back.
#include <filesystem>
#include <vector>

#include "evodyn/io/atomic_file.hpp"
#include "evodyn/io/genome_file.hpp"

namespace evodyn::testing {

// bits may be empty (a genome file without its bit string); parameters are the decoded values.
inline std::filesystem::path write_genome_file(const std::filesystem::path& path, const Config& config,
                                               const std::vector<double>& parameters, Bits bits = {}) {
  GenomeRecord record{config, std::move(bits), parameters};
  write_file_atomically(path, genome_to_json(record).dump());
  return path;
}

}  // namespace evodyn::testing
