#include "evodyn/ga/saved_structures.hpp"

#include <algorithm>

namespace evodyn::ga {

void offer_structure(std::vector<SavedStructure>& saved, std::size_t capacity,
                     std::span<const std::uint8_t> bits, const Encoding& encoding, double error,
                     std::int64_t generation) {
  if (capacity == 0) return;
  // Fast reject first: this runs for every evaluation of the run.
  if (saved.size() >= capacity && error >= saved.back().error) return;
  std::vector<double> parameters = encoding.decode(bits);
  auto same = std::find_if(saved.begin(), saved.end(),
                           [&](const SavedStructure& s) { return s.parameters == parameters; });
  if (same != saved.end()) {
    if (error >= same->error) return;
    saved.erase(same);
  }
  SavedStructure entry{Bits(bits.begin(), bits.end()), std::move(parameters), encoding.intervals(),
                       error, generation};
  auto at = std::upper_bound(saved.begin(), saved.end(), error,
                             [](double f, const SavedStructure& s) { return f < s.error; });
  saved.insert(at, std::move(entry));
  if (saved.size() > capacity) saved.pop_back();
}

}  // namespace evodyn::ga
