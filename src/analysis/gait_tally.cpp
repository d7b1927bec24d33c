#include "evodyn/analysis/gait_tally.hpp"

#include <algorithm>

#include "evodyn/base/error.hpp"

namespace evodyn {

GaitTally tally_gaits(std::span<const GaitSummary> walks) {
  if (walks.empty()) throw Error("gait tally: no walks");
  GaitTally t;
  t.walks = static_cast<int>(walks.size());
  t.speed_min = t.speed_max = walks.front().speed;
  double sum = 0.0, deviation_sum = 0.0;
  for (const GaitSummary& w : walks) {
    const bool tripod = w.tripod.value_or(false);
    const bool no_falls = w.falls.has_value() && *w.falls == 0;
    t.tripods += tripod;
    t.without_falls += no_falls;
    t.stable_tripods += tripod && no_falls;
    t.in_phase += w.in_phase_deviation && *w.in_phase_deviation <= w.tripod_tolerance;
    sum += w.speed;
    t.speed_min = std::min(t.speed_min, w.speed);
    t.speed_max = std::max(t.speed_max, w.speed);
    if (w.tripod_deviation) {
      ++t.with_tripod_deviation;
      deviation_sum += *w.tripod_deviation;
      t.tripod_deviation_max = std::max(t.tripod_deviation_max, *w.tripod_deviation);
    }
  }
  t.speed_mean = sum / t.walks;
  if (t.with_tripod_deviation > 0) t.tripod_deviation_mean = deviation_sum / t.with_tripod_deviation;
  return t;
}

nlohmann::json tally_to_json(const GaitTally& t) {
  nlohmann::json j{{"count", t.walks},
                   {"tripod", t.tripods},
                   {"without_falls", t.without_falls},
                   {"stable_tripod", t.stable_tripods},
                   {"in_phase", t.in_phase},
                   {"speed", {{"mean", t.speed_mean}, {"min", t.speed_min}, {"max", t.speed_max}}}};
  j["tripod_deviation"] = t.with_tripod_deviation == 0
                              ? nlohmann::json(nullptr)
                              : nlohmann::json{{"mean", t.tripod_deviation_mean}, {"max", t.tripod_deviation_max}};
  return j;
}

}  // namespace evodyn
