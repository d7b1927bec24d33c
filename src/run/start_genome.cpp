#include "evodyn/run/start_genome.hpp"

#include <cmath>
#include <cstdio>

#include "evodyn/base/error.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/io/genome_file.hpp"

namespace evodyn {
namespace {

bool inside(const Interval& part, const Interval& whole) {
  const double slack = 1e-9 * std::abs(whole.hi - whole.lo);
  return part.lo >= whole.lo - slack && part.hi <= whole.hi + slack && part.lo < part.hi;
}

std::string text_of(const Interval& i) {
  char text[64];
  std::snprintf(text, sizeof text, "[%g, %g]", i.lo, i.hi);
  return text;
}

}  // namespace

StartGenome read_start_genome(const std::filesystem::path& path, const Encoding& encoding, const Config& config,
                              TaskCatalog catalog) {
  const std::string source = "run.from: " + path.string();
  std::string text;
  const GenomeRecord genome = [&] {
    try {
      text = read_file(path);
      return parse_genome(text, path, catalog);
    } catch (const Error& e) {
      throw Error(std::string("run.from: ") + e.what());
    }
  }();
  auto fail = [&source](const std::string& why) -> StartGenome { throw Error(source + ": " + why); };

  const auto& params = encoding.params();
  if (genome.names.size() != params.size())
    return fail("a '" + genome.config.task_name() + "' genome of " + std::to_string(genome.names.size()) +
                " parameters; task '" + config.task_name() + "' evolves " + std::to_string(params.size()));
  for (std::size_t p = 0; p < params.size(); ++p)
    if (genome.names[p] != params[p].name)
      return fail("parameter " + std::to_string(p + 1) + " is '" + genome.names[p] + "', task '" +
                  config.task_name() + "' has '" + params[p].name + "' there");
  if (genome.config.get_int("encoding.bits_per_parameter") != encoding.bits_per_param())
    return fail("it has " + std::to_string(genome.config.get_int("encoding.bits_per_parameter")) +
                " bits per parameter, this run " + std::to_string(encoding.bits_per_param()));
  if (genome.config.get_string("encoding.grid") != config.get_string("encoding.grid"))
    return fail("it was encoded on the '" + genome.config.get_string("encoding.grid") + "' grid, this run uses '" +
                config.get_string("encoding.grid") + "'");
  if (genome.bits.size() != encoding.bit_count() || genome.intervals.size() != params.size())
    return fail("it holds no bits and intervals of this encoding (a best.json evodyn wrote has both)");
  for (std::size_t p = 0; p < params.size(); ++p)
    if (!inside(genome.intervals[p], encoding.intervals()[p]))
      return fail(params[p].name + "'s interval " + text_of(genome.intervals[p]) + " lies outside this run's range " +
                  text_of(encoding.intervals()[p]));
  return {genome.bits, genome.intervals, std::move(text)};
}

}  // namespace evodyn
