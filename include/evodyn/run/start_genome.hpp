#pragma once
// The genome a run's population starts around (`run.from`, `evodyn evolve --from`): a saved
// genome of any task whose controller has the same parameters, for example a planar walker's
// best.json for the 3-D insect. The population is the genome and copies of it with each bit
// flipped at run.from_flip_rate, on the genome's own DPE intervals, so that it decodes to the
// values it was scored with.
#include <filesystem>
#include <string>
#include <vector>

#include "evodyn/config/config.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/genome/encoding.hpp"

namespace evodyn {

struct StartGenome {
  Bits bits;
  std::vector<Interval> intervals;
  std::string text;  // the file as read, kept so that the run's from.json is the genome it started from
};

// Reads the genome at `path` and checks it against the run's `encoding` and `config`: the same
// parameter names in the same order, bits per parameter and grid, and intervals inside the
// run's ranges. Errors name the file and what does not match.
StartGenome read_start_genome(const std::filesystem::path& path, const Encoding& encoding, const Config& config,
                              TaskCatalog catalog);

}  // namespace evodyn
