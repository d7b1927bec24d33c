#include "evodyn/ga/saved_structures.hpp"

#include <algorithm>

namespace evodyn::ga {

void offer_structure(std::vector<SavedStructure>& saved, std::size_t capacity,
                     std::span<const std::uint8_t> bits, const Encoding& encoding, double fitness,
                     std::int64_t generation) {
  if (capacity == 0) return;
  // Fast reject first: this runs for every evaluation of the run.
  if (saved.size() >= capacity && fitness >= saved.back().fitness) return;
  std::vector<double> parameters = encoding.decode(bits);
  auto same = std::find_if(saved.begin(), saved.end(),
                           [&](const SavedStructure& s) { return s.parameters == parameters; });
  if (same != saved.end()) {
    if (fitness >= same->fitness) return;
    saved.erase(same);
  }
  SavedStructure entry{Bits(bits.begin(), bits.end()), std::move(parameters), encoding.intervals(),
                       fitness, generation};
  auto at = std::upper_bound(saved.begin(), saved.end(), fitness,
                             [](double f, const SavedStructure& s) { return f < s.fitness; });
  saved.insert(at, std::move(entry));
  if (saved.size() > capacity) saved.pop_back();
}

}  // namespace evodyn::ga
