#include "evodyn/analysis/gait.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "evodyn/base/error.hpp"
#include "evodyn/base/json_integer.hpp"

namespace evodyn {
namespace {

void check_trace(const GaitTrace& trace) {
  const std::size_t samples = trace.time.size();
  const std::size_t legs = trace.legs.size();
  auto fail = [](const std::string& what) { throw Error("gait trace: " + what); };
  if (!(trace.dt > 0.0)) fail("dt must be positive");
  if (legs == 0) fail("no legs");
  if (trace.foot_down.size() != samples) fail("foot_down has a different number of samples than time");
  for (const auto& row : trace.foot_down)
    if (row.size() != legs) fail("a foot_down sample does not have one entry per leg");
  if (!trace.body_x.empty() && trace.body_x.size() != samples) fail("body_x has a different number of samples than time");
  if (!trace.body_velocity.empty() && trace.body_velocity.size() != samples)
    fail("body_velocity has a different number of samples than time");
  if (trace.body_x.empty() && trace.body_velocity.empty()) fail("neither body_x nor body_velocity is recorded");
  if (!trace.stable.empty() && trace.stable.size() != samples) fail("stable has a different number of samples than time");
}

// Times of the samples at which the foot of `leg` lifts, within samples [first, end).
std::vector<double> swing_onsets(const GaitTrace& trace, std::size_t leg, std::size_t first) {
  std::vector<double> onsets;
  for (std::size_t i = first + 1; i < trace.time.size(); ++i)
    if (trace.foot_down[i - 1][leg] && !trace.foot_down[i][leg]) onsets.push_back(trace.time[i]);
  return onsets;
}

// Fraction of samples in [begin, end) whose foot is down.
double stance_fraction(const GaitTrace& trace, std::size_t leg, std::size_t begin, std::size_t end) {
  std::size_t down = 0;
  for (std::size_t i = begin; i < end; ++i) down += trace.foot_down[i][leg] ? 1 : 0;
  return end > begin ? static_cast<double>(down) / static_cast<double>(end - begin) : 0.0;
}

std::size_t first_sample_at_or_after(const GaitTrace& trace, double t) {
  // Half a sample of slack so a transient given as a multiple of dt keeps the sample at it.
  const double slack = 0.5 * trace.dt;
  return static_cast<std::size_t>(
      std::lower_bound(trace.time.begin(), trace.time.end(), t - slack) - trace.time.begin());
}

double wrap_phase(double phase) {
  phase -= std::floor(phase);
  return phase >= 1.0 ? 0.0 : phase;
}

struct PhaseEstimate {
  double mean;
  double spread;
};

// Each onset of a leg that falls in a complete cycle of the reference leg
// [r_k, r_k+1) gets the phase (t - r_k) / (r_k+1 - r_k); their circular mean is
// the leg's phase, so phases near 0 and near 1 average to 0 rather than 0.5.
std::optional<PhaseEstimate> phase_against(std::span<const double> onsets, std::span<const double> reference) {
  double sum_cos = 0.0, sum_sin = 0.0;
  int count = 0;
  std::size_t k = 0;
  for (const double t : onsets) {
    while (k + 1 < reference.size() && reference[k + 1] <= t) ++k;
    if (k + 1 >= reference.size() || t < reference[k]) continue;
    const double phase = (t - reference[k]) / (reference[k + 1] - reference[k]);
    sum_cos += std::cos(2.0 * std::numbers::pi * phase);
    sum_sin += std::sin(2.0 * std::numbers::pi * phase);
    ++count;
  }
  if (count == 0) return std::nullopt;
  const double length = std::hypot(sum_cos, sum_sin) / count;
  const double mean = std::atan2(sum_sin, sum_cos) / (2.0 * std::numbers::pi);
  // Circular standard deviation sqrt(-2 ln R), in cycles; R is kept off 0 so
  // phases that cancel out report a large, finite spread.
  // (max with +0.0 also turns the -0.0 of a perfect lock into 0.)
  const double spread =
      std::sqrt(std::max(0.0, -2.0 * std::log(std::clamp(length, 1e-12, 1.0)))) / (2.0 * std::numbers::pi);
  return PhaseEstimate{wrap_phase(mean), spread};
}

std::size_t reference_leg(const std::vector<std::string>& legs) {
  const auto it = std::find(legs.begin(), legs.end(), "L1");
  return it == legs.end() ? 0 : static_cast<std::size_t>(it - legs.begin());
}

// The tripod gait: L1, R2, L3 together, R1, L2, R3 half a cycle later.
const std::vector<std::pair<std::string, double>>& tripod_targets() {
  static const std::vector<std::pair<std::string, double>> targets{
      {"L1", 0.0}, {"R2", 0.0}, {"L3", 0.0}, {"R1", 0.5}, {"L2", 0.5}, {"R3", 0.5}};
  return targets;
}

const LegGait* find_leg(const std::vector<LegGait>& legs, const std::string& label) {
  const auto it = std::find_if(legs.begin(), legs.end(), [&](const LegGait& g) { return g.label == label; });
  return it == legs.end() ? nullptr : &*it;
}

bool has_tripod_legs(const std::vector<LegGait>& legs) {
  return legs.size() == tripod_targets().size() &&
         std::all_of(tripod_targets().begin(), tripod_targets().end(),
                     [&](const auto& target) { return find_leg(legs, target.first) != nullptr; });
}

// Offsets on the circle of phases: the best common value is the middle of the shortest
// arc holding every offset, and the deviation is half that arc.
double half_shortest_arc(std::vector<double> offsets) {
  std::sort(offsets.begin(), offsets.end());
  double largest_gap = offsets.front() + 1.0 - offsets.back();
  for (std::size_t i = 1; i < offsets.size(); ++i) largest_gap = std::max(largest_gap, offsets[i] - offsets[i - 1]);
  return 0.5 * (1.0 - largest_gap);
}

// The offsets are each leg's phase minus its tripod target. Measured this way, a tripod
// whose legs lift in a small rear-to-front wave is near 0 even when L1, the phase
// reference, lifts at one end of the wave.
std::optional<double> tripod_deviation(const std::vector<LegGait>& legs) {
  if (!has_tripod_legs(legs)) return std::nullopt;
  std::vector<double> offsets;
  for (const auto& [label, target] : tripod_targets()) {
    const LegGait* g = find_leg(legs, label);
    if (!g->phase) return std::nullopt;
    offsets.push_back(wrap_phase(*g->phase - target));
  }
  return half_shortest_arc(std::move(offsets));
}

std::optional<double> in_phase_deviation(const std::vector<LegGait>& legs) {
  if (legs.size() < 2) return std::nullopt;
  std::vector<double> phases;
  for (const LegGait& g : legs) {
    if (!g.phase) return std::nullopt;
    phases.push_back(*g.phase);
  }
  return half_shortest_arc(std::move(phases));
}

// "L1, R2, L3 in phase, anti-phase to R1, L2, R3": every leg within the tolerance of one
// common tripod pattern, each phase steady from cycle to cycle within it too.
std::optional<bool> is_tripod(const std::vector<LegGait>& legs, std::optional<double> deviation, double tolerance) {
  if (!has_tripod_legs(legs)) return std::nullopt;
  if (!deviation || *deviation > tolerance) return false;
  return std::all_of(legs.begin(), legs.end(), [&](const LegGait& g) { return *g.phase_spread <= tolerance; });
}

}  // namespace

GaitSummary analyze_gait(const GaitTrace& trace, const GaitOptions& options) {
  check_trace(trace);
  if (!(options.transient >= 0.0)) throw Error("gait analysis: the transient must be >= 0");
  if (!(options.tripod_tolerance > 0.0 && options.tripod_tolerance <= 0.5))
    throw Error("gait analysis: the tripod tolerance must be in (0, 0.5] cycles");
  const std::size_t end = trace.time.size();
  const std::size_t first = end == 0 ? 0 : first_sample_at_or_after(trace, trace.time.front() + options.transient);
  if (end < first + 2)
    throw Error("gait analysis: fewer than two samples after the transient of " + std::to_string(options.transient));

  GaitSummary summary;
  summary.start_time = trace.time[first];
  summary.end_time = trace.time.back();
  summary.tripod_tolerance = options.tripod_tolerance;
  const double window = summary.end_time - summary.start_time;
  if (!trace.body_x.empty()) {
    summary.speed = (trace.body_x.back() - trace.body_x[first]) / window;
  } else {
    double sum = 0.0;
    for (std::size_t i = first; i < end; ++i) sum += trace.body_velocity[i];
    summary.speed = sum / static_cast<double>(end - first);
  }

  std::vector<std::vector<double>> onsets(trace.legs.size());
  for (std::size_t leg = 0; leg < trace.legs.size(); ++leg) onsets[leg] = swing_onsets(trace, leg, first);
  const std::vector<double>& reference = onsets[reference_leg(trace.legs)];

  for (std::size_t leg = 0; leg < trace.legs.size(); ++leg) {
    const std::vector<double>& own = onsets[leg];
    LegGait gait;
    gait.label = trace.legs[leg];
    gait.swing_onsets = static_cast<int>(own.size());
    if (own.size() >= 2) {
      gait.step_frequency = static_cast<double>(own.size() - 1) / (own.back() - own.front());
      // Over whole cycles only, so a window that cuts a cycle does not bias it.
      gait.duty_factor = stance_fraction(trace, leg, first_sample_at_or_after(trace, own.front()),
                                         first_sample_at_or_after(trace, own.back()));
    } else {
      gait.duty_factor = stance_fraction(trace, leg, first, end);
    }
    if (const auto estimate = phase_against(own, reference)) {
      gait.phase = estimate->mean;
      gait.phase_spread = estimate->spread;
    }
    summary.step_frequency += gait.step_frequency;
    summary.duty_factor += gait.duty_factor;
    summary.legs.push_back(gait);
  }
  summary.step_frequency /= static_cast<double>(trace.legs.size());
  summary.duty_factor /= static_cast<double>(trace.legs.size());
  summary.tripod_deviation = tripod_deviation(summary.legs);
  summary.tripod = is_tripod(summary.legs, summary.tripod_deviation, options.tripod_tolerance);
  summary.in_phase_deviation = in_phase_deviation(summary.legs);

  if (!trace.stable.empty()) {
    std::size_t stable = 0;
    int falls = 0;
    for (std::size_t i = first; i < end; ++i) {
      stable += trace.stable[i] ? 1 : 0;
      if (i > first && trace.stable[i - 1] && !trace.stable[i]) ++falls;
    }
    summary.stable_fraction = static_cast<double>(stable) / static_cast<double>(end - first);
    summary.falls = falls;
  }
  return summary;
}

nlohmann::json gait_to_json(const GaitSummary& summary) {
  auto optional = [](const auto& value) { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["speed"] = summary.speed;
  j["step_frequency"] = summary.step_frequency;
  j["duty_factor"] = summary.duty_factor;
  j["tripod"] = optional(summary.tripod);
  j["tripod_tolerance"] = summary.tripod_tolerance;
  j["tripod_deviation"] = optional(summary.tripod_deviation);
  j["in_phase_deviation"] = optional(summary.in_phase_deviation);
  j["window"] = {summary.start_time, summary.end_time};
  j["stable_fraction"] = optional(summary.stable_fraction);
  j["falls"] = optional(summary.falls);
  j["phases"] = nlohmann::json::object();
  j["legs"] = nlohmann::json::object();
  for (const auto& leg : summary.legs) {
    j["phases"][leg.label] = optional(leg.phase);
    j["legs"][leg.label] = {{"swing_onsets", leg.swing_onsets},
                            {"step_frequency", leg.step_frequency},
                            {"duty_factor", leg.duty_factor},
                            {"phase", optional(leg.phase)},
                            {"phase_spread", optional(leg.phase_spread)}};
  }
  return j;
}

GaitSummary gait_from_json(const nlohmann::json& j, const std::string& source) {
  auto read = [](const nlohmann::json& value, auto type) {
    if constexpr (std::integral<decltype(type)> && !std::same_as<decltype(type), bool>)
      return json_integer<decltype(type)>(value);
    else
      return value.get<decltype(type)>();
  };
  auto optional = [&](const nlohmann::json& value, auto type) {
    return value.is_null() ? std::optional<decltype(type)>() : std::optional(read(value, type));
  };
  try {
    GaitSummary s;
    s.speed = j.at("speed").get<double>();
    s.step_frequency = j.at("step_frequency").get<double>();
    s.duty_factor = j.at("duty_factor").get<double>();
    s.tripod = optional(j.at("tripod"), bool{});
    s.tripod_tolerance = j.at("tripod_tolerance").get<double>();
    s.tripod_deviation = optional(j.at("tripod_deviation"), double{});
    s.in_phase_deviation = optional(j.at("in_phase_deviation"), double{});
    s.start_time = j.at("window").at(0).get<double>();
    s.end_time = j.at("window").at(1).get<double>();
    s.stable_fraction = optional(j.at("stable_fraction"), double{});
    s.falls = optional(j.at("falls"), int{});
    for (const auto& [label, leg] : j.at("legs").items())
      s.legs.push_back({label, json_integer<int>(leg.at("swing_onsets")), leg.at("step_frequency").get<double>(),
                        leg.at("duty_factor").get<double>(), optional(leg.at("phase"), double{}),
                        optional(leg.at("phase_spread"), double{})});
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": not a gait summary: " + e.what());
  }
}

}  // namespace evodyn
