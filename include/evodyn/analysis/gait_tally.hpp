#pragma once
// One controller walked many times from fresh random starts (leg angles, neuron
// states): how often it settles into a statically stable tripod, and how its speed
// spreads. A single walk's verdict can be luck, as a single noisy draw can.
#include <span>

#include <nlohmann/json.hpp>

#include "evodyn/analysis/gait.hpp"

namespace evodyn {

struct GaitTally {
  int walks = 0;
  int tripods = 0;         // tripod verdict true
  int without_falls = 0;   // walks with stability figures and no fall
  int stable_tripods = 0;  // both at once
  int in_phase = 0;        // in-phase deviation within the walk's tripod tolerance (pronking)
  double speed_mean = 0.0, speed_min = 0.0, speed_max = 0.0;
  int with_tripod_deviation = 0;  // walks whose tripod deviation is defined
  double tripod_deviation_mean = 0.0, tripod_deviation_max = 0.0;  // over those walks
};

// Throws Error for an empty list.
GaitTally tally_gaits(std::span<const GaitSummary> walks);
// {"count", "tripod", "without_falls", "stable_tripod", "in_phase", "speed": {"mean", "min", "max"},
//  "tripod_deviation": {"mean", "max"} or null when no walk defines it}
nlohmann::json tally_to_json(const GaitTally& tally);

}  // namespace evodyn
