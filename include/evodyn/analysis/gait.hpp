#pragma once
// The gait a walk amounts to: the walker task traces a GaitTrace
// (tasks/walker/trace.hpp); the analysis turns it into speed, stepping frequency,
// duty factor, phases relative to L1 and a tripod verdict, and draws the gait
// diagram (Fig. 13: one row per leg, black bars for swing).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evodyn/tasks/walker/trace.hpp"

namespace evodyn {

struct GaitOptions {
  // Time skipped at the start of the trace, so the transient from random leg
  // angles and neuron states does not blur the steady gait.
  double transient = 0.0;
  // Largest circular distance, in cycles, between a leg's phase and the best-fitting
  // tripod pattern (L1, R2, L3 at one phase, R1, L2, R3 half a cycle later; see
  // GaitSummary::tripod_deviation), and largest cycle-to-cycle spread (circular
  // standard deviation) of a leg's phase.
  double tripod_tolerance = 0.1;
};

struct LegGait {
  std::string label;
  int swing_onsets = 0;          // stance -> swing transitions in the analysed window
  double step_frequency = 0.0;   // cycles per time unit; 0 with fewer than two onsets
  double duty_factor = 0.0;      // fraction of the cycle in stance
  // Swing-onset phase relative to the first leg (L1), in [0, 1): null when the
  // first leg or this leg has no complete cycle to measure against.
  std::optional<double> phase;
  std::optional<double> phase_spread;  // circular standard deviation of the phase, in cycles
};

struct GaitSummary {
  double start_time = 0.0, end_time = 0.0;  // the analysed window
  double speed = 0.0;                       // mean forward velocity
  double step_frequency = 0.0;              // mean over legs
  double duty_factor = 0.0;                 // mean over legs
  std::vector<LegGait> legs;
  // Only defined for six legs labelled L1..L3, R1..R3; null otherwise.
  std::optional<bool> tripod;
  double tripod_tolerance = 0.1;
  // How far the gait is from a tripod: the largest distance, in cycles, of a leg's phase
  // from the best-fitting tripod pattern (0 for a perfect tripod, at most 5/12). No leg
  // is the reference, so a tripod with a small wave inside each triple is near 0
  // wherever L1 lifts in the wave. Null when the tripod verdict is, or a leg has no phase.
  std::optional<double> tripod_deviation;
  // How far the gait is from pronking, every leg swinging at once: the largest distance,
  // in cycles, of a leg's phase from the legs' best common phase (0 when all lift
  // together). A pronking insect falls in every swing. Any leg count; null when a leg
  // has no phase.
  std::optional<double> in_phase_deviation;
  std::optional<double> stable_fraction;  // fraction of samples statically stable
  std::optional<int> falls;               // stable -> unstable transitions
};

// Throws Error when the trace's columns disagree in length or it has fewer than
// two samples after the transient.
GaitSummary analyze_gait(const GaitTrace& trace, const GaitOptions& options = {});

// The summary as JSON: speed, step_frequency, duty_factor (mean), phases (leg ->
// phase or null), tripod (bool or null), tripod_tolerance, tripod_deviation (or null),
// in_phase_deviation (or null), and per-leg details.
nlohmann::json gait_to_json(const GaitSummary& summary);
// The inverse of gait_to_json (legs in label order, as the JSON object holds them); throws
// Error naming `source` for JSON of another shape.
GaitSummary gait_from_json(const nlohmann::json& j, const std::string& source);

// Fig. 13: one row per leg in trace order (first on top), a black bar for every
// swing, white for stance, time on x. Written atomically as PNG.
void save_gait_diagram(const GaitTrace& trace, const std::filesystem::path& png, const std::string& title);

}  // namespace evodyn
