#include "evodyn/analysis/chemotaxis_behavior.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

std::size_t first_within(const ChemotaxisTrace& trace, double radius, std::size_t end) {
  for (std::size_t i = 0; i < end; ++i)
    if (trace.distance[i] <= radius) return i;
  return end;
}

// Signed angle from the heading to the direction of the patch: positive = patch on the left.
double patch_bearing(const ChemotaxisTrace& trace, const ChemotaxisArena& arena, std::size_t i) {
  const double toward = std::atan2(arena.patch_y - trace.y[i], arena.patch_x - trace.x[i]);
  return std::remainder(toward - trace.heading[i], 2 * std::numbers::pi);
}

using CriterionField = double BehaviorCriteria::*;

const std::vector<std::pair<std::string, CriterionField>>& named_criteria() {
  static const std::vector<std::pair<std::string, CriterionField>> fields = {
      {"stop_speed", &BehaviorCriteria::stop_speed},
      {"orbit_cv", &BehaviorCriteria::orbit_cv},
      {"small_circle_radius", &BehaviorCriteria::small_circle_radius},
      {"far_distance", &BehaviorCriteria::far_distance},
      {"reversal_turn_rate", &BehaviorCriteria::reversal_turn_rate},
      {"klinotaxis_reversal_rate", &BehaviorCriteria::klinotaxis_reversal_rate}};
  return fields;
}

CriterionField criterion_field(const std::string& name) {
  for (const auto& [known, field] : named_criteria())
    if (known == name) return field;
  std::string known;
  for (const auto& entry : named_criteria()) known += (known.empty() ? "" : ", ") + entry.first;
  throw Error("unknown behaviour criterion '" + name + "' (known: " + known + ")");
}

}  // namespace

std::vector<std::string> behavior_criterion_names() {
  std::vector<std::string> names;
  for (const auto& entry : named_criteria()) names.push_back(entry.first);
  return names;
}

double behavior_criterion(const BehaviorCriteria& criteria, const std::string& name) {
  return criteria.*criterion_field(name);
}

void set_behavior_criterion(BehaviorCriteria& criteria, const std::string& name, double value) {
  const CriterionField field = criterion_field(name);
  if (!(value > 0) || !std::isfinite(value))
    throw Error("behaviour criterion " + name + " must be a positive number, not " + (std::ostringstream() << value).str());
  criteria.*field = value;
}

NearPatchBehavior classify_near_patch(const ChemotaxisTrace& trace, const ChemotaxisArena& arena,
                                      const BehaviorCriteria& criteria) {
  NearPatchBehavior b;
  const std::size_t n = trace.distance.size();
  const std::size_t arrival = first_within(trace, criteria.success_radius, n);
  if (arrival + 1 >= n) return b;
  b.arrived = true;
  b.arrival_time = trace.time[arrival];
  const double count = static_cast<double>(n - arrival);
  double path = 0.0, cx = 0.0, cy = 0.0, sum_d = 0.0, sum_d2 = 0.0;
  for (std::size_t i = arrival; i < n; ++i) {
    if (i > arrival) path += std::hypot(trace.x[i] - trace.x[i - 1], trace.y[i] - trace.y[i - 1]);
    cx += trace.x[i];
    cy += trace.y[i];
    sum_d += trace.distance[i];
    sum_d2 += trace.distance[i] * trace.distance[i];
    if (i > arrival && trace.distance[i] <= arena.patch_radius && trace.distance[i - 1] > arena.patch_radius)
      ++b.crossings;
  }
  cx /= count;
  cy /= count;
  double spread = 0.0;
  for (std::size_t i = arrival; i < n; ++i) spread += std::pow(trace.x[i] - cx, 2) + std::pow(trace.y[i] - cy, 2);
  b.gyration_radius = std::sqrt(spread / count);
  b.mean_speed = path / ((count - 1) * trace.dt);
  b.mean_distance = sum_d / count;
  const double variance = std::max(0.0, sum_d2 / count - b.mean_distance * b.mean_distance);
  b.distance_cv = b.mean_distance > 0 ? std::sqrt(variance) / b.mean_distance : 0.0;
  const double centre_offset = std::hypot(cx - arena.patch_x, cy - arena.patch_y);
  if (b.mean_speed < criteria.stop_speed)
    b.label = "stop";
  else if (centre_offset <= 0.5 * b.mean_distance && b.distance_cv < criteria.orbit_cv)
    b.label = "orbit";
  else if (b.gyration_radius <= criteria.small_circle_radius)
    b.label = "small circle";
  else if (b.crossings >= 2)
    b.label = "patrol";
  else
    b.label = "irregular";
  return b;
}

ApproachBehavior classify_approach(const ChemotaxisTrace& trace, const ChemotaxisArena& arena, std::size_t begin,
                                   std::size_t end, const BehaviorCriteria& criteria) {
  ApproachBehavior a;
  if (end <= begin) return a;
  a.duration = static_cast<double>(end - begin) * trace.dt;
  int side = 0, reversals = 0;
  double toward = 0.0, total = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double w = trace.turn_rate[i];
    const int now = w > criteria.reversal_turn_rate ? 1 : (w < -criteria.reversal_turn_rate ? -1 : side);
    if (now != side && side != 0) ++reversals;
    side = now;
    const double bearing = patch_bearing(trace, arena, i);
    toward += w * (bearing > 0 ? 1.0 : (bearing < 0 ? -1.0 : 0.0));
    total += std::abs(w);
  }
  a.reversal_rate = reversals / a.duration;
  a.bias = total > 0 ? toward / total : 0.0;
  if (a.bias <= 0)
    a.label = "other";
  else if (a.reversal_rate >= criteria.klinotaxis_reversal_rate)
    a.label = "klinotaxis";
  else
    a.label = "tropotaxis";
  return a;
}

TrialBehavior analyze_chemotaxis_trial(ChemotaxisEpisode& episode, const ChemotaxisStart& start, Rng& rng,
                                       const BehaviorCriteria& criteria) {
  const int steps = episode.model().steps();
  const ChemotaxisTrace trace = trace_chemotaxis_trial(episode, start, rng, 2 * steps);
  const ChemotaxisArena& arena = episode.model().arena();
  TrialBehavior t;
  t.start = start;
  t.distance_at_duration = trace.distance[steps - 1];
  t.distance_at_twice = trace.distance.back();
  t.success = t.distance_at_duration <= criteria.success_radius;
  t.remains = t.success && t.distance_at_twice <= criteria.success_radius;
  t.near_patch = classify_near_patch(trace, arena, criteria);
  const std::size_t arrival = first_within(trace, criteria.success_radius, trace.distance.size());
  const std::size_t close = first_within(trace, criteria.far_distance, arrival);
  t.far = classify_approach(trace, arena, 0, close, criteria);
  t.near = classify_approach(trace, arena, close, arrival, criteria);
  return t;
}

}  // namespace evodyn
