#include "evodyn/analysis/gait_tally.hpp"

#include <algorithm>

#include "evodyn/error.hpp"

namespace evodyn {

GaitTally tally_gaits(std::span<const GaitSummary> walks) {
  if (walks.empty()) throw Error("gait tally: no walks");
  GaitTally t;
  t.walks = static_cast<int>(walks.size());
  t.speed_min = t.speed_max = walks.front().speed;
  double sum = 0.0;
  for (const GaitSummary& w : walks) {
    const bool tripod = w.tripod.value_or(false);
    const bool no_falls = w.falls.has_value() && *w.falls == 0;
    t.tripods += tripod;
    t.without_falls += no_falls;
    t.stable_tripods += tripod && no_falls;
    sum += w.speed;
    t.speed_min = std::min(t.speed_min, w.speed);
    t.speed_max = std::max(t.speed_max, w.speed);
  }
  t.speed_mean = sum / t.walks;
  return t;
}

nlohmann::json tally_to_json(const GaitTally& t) {
  return {{"count", t.walks},
          {"tripod", t.tripods},
          {"without_falls", t.without_falls},
          {"stable_tripod", t.stable_tripods},
          {"speed", {{"mean", t.speed_mean}, {"min", t.speed_min}, {"max", t.speed_max}}}};
}

}  // namespace evodyn
