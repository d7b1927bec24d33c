#pragma once
// Dynamic Parameter Encoding (Schraudolph & Belew 1990), as in GAucsd's dpe.c:
// when the population has (nearly) abandoned one half of a parameter's interval
// for long enough, halve the interval, re-using the freed bit for precision.
#include <cstddef>
#include <cstdint>
#include <span>

#include "evodyn/genome/encoding.hpp"
#include "evodyn/base/rng.hpp"

namespace evodyn::ga {

// How many individuals have parameter p's top Gray bit 1, top bit 0, second bit 0.
struct DpeCounts {
  double top_one = 0.0;
  double top_zero = 0.0;
  double second_zero = 0.0;
};

DpeCounts count_dpe_bits(std::span<const Bits> population, std::size_t param, int bits_per_param);

// Exponential smoothing with time constant tau generations (GAucsd's DPEfreq):
// smoothed <- smoothed * (1 - 1/tau) + count / tau, for each of the three counts.
void smooth_dpe_counts(DpeCounts& smoothed, const DpeCounts& count, double tau);

// The counts as GAucsd's dpe.c compares them: the smoothed top-one and second-zero counts
// truncated to integers, and the top-zero count taken from the truncated top-one count as
// N - one + 1, which makes the upper half's test stricter than the lower's by one to two
// individuals. Fed to dpe_decision with few truncated too, this is GAucsd's decision.
DpeCounts truncated_dpe_counts(const DpeCounts& smoothed, std::int64_t population_size);

// Which half to zoom into, or 0 for none. 'L' when few individuals hold the top
// bit 1 (they all sit in the lower half), 'U' when few hold top bit 0, and 'M'
// when the second-bit-0 count (the outer quarters) is below both `few` and the
// minority top-bit count that triggered 'L' or 'U'.
char dpe_decision(const DpeCounts& smoothed, double few);

// The half of an interval a zoom keeps: lower [lo, mid], upper [mid, hi],
// middle [lo + w/4, hi - w/4].
Interval zoom_interval(const Interval& interval, char half);

// Re-maps parameter p of one genome for a zoom into `half`: drops the Gray bit
// the zoom fixes (the top one for 'L'/'U', the second for 'M'), shifts the lower
// bits up, inverts the new bit at the dropped position for 'U'/'M' (so the Gray
// code of a genome already inside the new interval keeps its value to within
// one new step; exactly, up to the new bit, on GAucsd's grid), and draws the new
// lowest bit at random. A genome outside the new interval is reflected into it.
void zoom_genome(std::span<std::uint8_t> bits, std::size_t param, int bits_per_param, char half,
                 Rng& rng);

}  // namespace evodyn::ga
