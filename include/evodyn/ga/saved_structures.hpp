#pragma once
// "Structures saved": the best distinct genomes ever scored, best first.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "evodyn/genome/encoding.hpp"
#include "evodyn/ga/genetic_algorithm.hpp"

namespace evodyn::ga {

// Offers a scored genome to `saved` (sorted by error, at most `capacity`).
// Genomes are the same when they decode to the same parameters (under DPE the
// same bits mean different values once an interval has zoomed). A genome scored
// again keeps the lowest error it ever got: evaluations are noisy, and the run
// driver re-scores the final results over fresh draws anyway.
void offer_structure(std::vector<SavedStructure>& saved, std::size_t capacity,
                     std::span<const std::uint8_t> bits, const Encoding& encoding, double error,
                     std::int64_t generation);

}  // namespace evodyn::ga
