// The behaviour classifiers against their own criteria: for each threshold of
// BehaviorCriteria, a synthetic path just inside it and one just outside, so a shifted or
// inverted comparison changes a label here before it changes a verdict of the reproduction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "evodyn/analysis/chemotaxis_behavior.hpp"
#include "evodyn/base/error.hpp"
#include "support/synthetic_paths.hpp"

namespace evodyn {
namespace {

using testing::circle_trace;
using testing::path_trace;
using testing::test_arena;

const BehaviorCriteria kCriteria;  // the defaults the reproduction uses

NearPatchBehavior near_patch(const ChemotaxisTrace& t) { return classify_near_patch(t, test_arena(), kCriteria); }

// Along +x from the patch centre at a constant speed (px per time unit).
ChemotaxisTrace straight(double speed, int steps) {
  std::vector<double> x, y(steps, 0.0);
  for (int i = 0; i < steps; ++i) x.push_back(speed * 0.1 * i);
  return path_trace(x, y);
}

TEST(NearPatchBoundary, StopIsAMeanSpeedBelowStopSpeed) {
  const NearPatchBehavior slow = near_patch(straight(0.95 * kCriteria.stop_speed, 1000));
  EXPECT_EQ(slow.label, "stop");
  EXPECT_NEAR(slow.mean_speed, 0.95 * kCriteria.stop_speed, 1e-9);
  EXPECT_NE(near_patch(straight(1.05 * kCriteria.stop_speed, 1000)).label, "stop");
}

// Ten turns about the patch at a distance 15 (1 + a sin 3 theta): the distance's coefficient of
// variation is a / sqrt(2) and the path's centre stays on the patch.
ChemotaxisTrace wobbly_orbit(double a) {
  std::vector<double> x, y;
  const int steps = static_cast<int>(std::lround(10 * 2 * std::numbers::pi / 0.02));
  for (int i = 0; i < steps; ++i) {
    const double theta = 0.02 * i;
    const double r = 15.0 * (1 + a * std::sin(3 * theta));
    x.push_back(r * std::cos(theta));
    y.push_back(r * std::sin(theta));
  }
  return path_trace(x, y);
}

TEST(NearPatchBoundary, OrbitIsADistanceThatVariesLessThanOrbitCv) {
  const double a_inside = 0.9 * kCriteria.orbit_cv * std::sqrt(2.0);
  const NearPatchBehavior steady = near_patch(wobbly_orbit(a_inside));
  EXPECT_EQ(steady.label, "orbit");
  EXPECT_NEAR(steady.distance_cv, 0.9 * kCriteria.orbit_cv, 0.01);
  const NearPatchBehavior wobbling = near_patch(wobbly_orbit(1.1 * kCriteria.orbit_cv * std::sqrt(2.0)));
  EXPECT_NE(wobbling.label, "orbit");
  EXPECT_NEAR(wobbling.distance_cv, 1.1 * kCriteria.orbit_cv, 0.01);
}

// Laps of a circle of radius 15 about the patch, each followed by a dwell at (15, 0) that takes
// `share` of the samples: the distance never varies, and the path's centre moves 15 x share off
// the patch (an orbit needs it within half the mean distance).
ChemotaxisTrace lopsided_orbit(double share) {
  constexpr int kLap = 600;
  const int dwell = static_cast<int>(std::lround(kLap * share / (1 - share)));
  std::vector<double> x, y;
  for (int lap = 0; lap < 4; ++lap) {
    for (int i = 0; i < kLap; ++i) {
      x.push_back(15 * std::cos(2 * std::numbers::pi * i / kLap));
      y.push_back(15 * std::sin(2 * std::numbers::pi * i / kLap));
    }
    for (int i = 0; i < dwell; ++i) {
      x.push_back(15 * std::cos(0.01 * std::sin(i)));
      y.push_back(15 * std::sin(0.01 * std::sin(i)));
    }
  }
  return path_trace(x, y);
}

TEST(NearPatchBoundary, OrbitIsCentredWithinHalfTheMeanDistance) {
  EXPECT_EQ(near_patch(lopsided_orbit(0.45)).label, "orbit");
  EXPECT_NE(near_patch(lopsided_orbit(0.55)).label, "orbit");
  EXPECT_LT(near_patch(lopsided_orbit(0.55)).distance_cv, 1e-9);
}

// A circle beside the patch (its centre 15 from the patch centre, so not an orbit): the radius
// of gyration is the circle's radius. Bigger circles pass over the patch, so they patrol it.
TEST(NearPatchBoundary, SmallCircleIsAGyrationRadiusUpToSmallCircleRadius) {
  const double r = kCriteria.small_circle_radius;
  const NearPatchBehavior small = near_patch(circle_trace(15, 0, 0.97 * r, 5, 3000));
  EXPECT_EQ(small.label, "small circle");
  EXPECT_NEAR(small.gyration_radius, 0.97 * r, 0.02 * r);
  EXPECT_EQ(near_patch(circle_trace(15, 0, 1.03 * r, 5, 3000)).label, "patrol");
}

// From 19 px left of the patch to the right at speed 5, then (when back_to is set) back to the left.
ChemotaxisTrace passes(std::optional<double> back_to) {
  std::vector<double> x;
  for (double p = -19; p < 60; p += 0.5) x.push_back(p);
  if (back_to)
    for (double p = 60; p > *back_to; p -= 0.5) x.push_back(p);
  return path_trace(x, std::vector<double>(x.size(), 0.0));
}

TEST(NearPatchBoundary, PatrolNeedsTwoCrossingsIntoThePatch) {
  const NearPatchBehavior once = near_patch(passes(std::nullopt));
  EXPECT_EQ(once.crossings, 1);
  EXPECT_EQ(once.label, "irregular");
  const NearPatchBehavior twice = near_patch(passes(-60.0));
  EXPECT_EQ(twice.crossings, 2);
  EXPECT_EQ(twice.label, "patrol");
}

// Far from the patch (x = 200), heading +y, so the patch lies to the agent's left: a turn rate
// of bias + amplitude sin(2 pi t / period), for 200 time units.
ApproachBehavior approach(double bias, double amplitude, double period, const BehaviorCriteria& criteria = kCriteria) {
  ChemotaxisTrace t = path_trace(std::vector<double>(2000, 200.0), std::vector<double>(2000, 0.0));
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    t.heading[i] = std::numbers::pi / 2;
    t.turn_rate[i] = bias + amplitude * std::sin(2 * std::numbers::pi * t.time[i] / period);
  }
  return classify_approach(t, test_arena(), 0, t.time.size(), criteria);
}

// Two reversals per period: the boundary rate 0.2 falls at a period of 10.
TEST(ApproachBoundary, KlinotaxisIsAReversalRateOfAtLeastKlinotaxisReversalRate) {
  const ApproachBehavior fast = approach(0.5, 2.0, 9.0);
  EXPECT_EQ(fast.label, "klinotaxis");
  EXPECT_GT(fast.reversal_rate, kCriteria.klinotaxis_reversal_rate);
  const ApproachBehavior slow = approach(0.5, 2.0, 11.0);
  EXPECT_EQ(slow.label, "tropotaxis");
  EXPECT_LT(slow.reversal_rate, kCriteria.klinotaxis_reversal_rate);
}

// A swing counts as a reversal only when it passes reversal_turn_rate the other way.
TEST(ApproachBoundary, AReversalMustPassReversalTurnRate) {
  const double reach = kCriteria.reversal_turn_rate;
  EXPECT_EQ(approach(0.5, 0.5 + 0.9 * reach, 4.0).label, "tropotaxis");  // dips to -0.9 x the threshold
  EXPECT_EQ(approach(0.5, 0.5 + 1.1 * reach, 4.0).label, "klinotaxis");  // and to -1.1 x
}

TEST(ApproachBoundary, TheBiasTowardThePatchMustBePositive) {
  const ApproachBehavior toward = approach(0.05, 2.0, 4.0);
  EXPECT_GT(toward.bias, 0.0);
  EXPECT_EQ(toward.label, "klinotaxis");
  const ApproachBehavior away = approach(-0.05, 2.0, 4.0);
  EXPECT_LT(away.bias, 0.0);
  EXPECT_EQ(away.label, "other");
  EXPECT_EQ(approach(0.05, 0.0, 4.0).label, "tropotaxis");
  EXPECT_EQ(approach(-0.05, 0.0, 4.0).label, "other");
}

// The thresholds a user sets by name (`analyze behavior --criterion`) are the ones classify_approach reads.
TEST(BehaviorCriteriaByName, SetTheFieldTheClassifierReads) {
  BehaviorCriteria slower = kCriteria;
  set_behavior_criterion(slower, "klinotaxis_reversal_rate", 0.15);
  EXPECT_EQ(approach(0.5, 2.0, 11.0).label, "tropotaxis");           // 0.18 reversals per time unit
  EXPECT_EQ(approach(0.5, 2.0, 11.0, slower).label, "klinotaxis");
  BehaviorCriteria gentler = kCriteria;
  set_behavior_criterion(gentler, "reversal_turn_rate", 0.2);
  EXPECT_EQ(approach(0.5, 0.8, 4.0).label, "tropotaxis");            // dips to -0.3: not past -0.4
  EXPECT_EQ(approach(0.5, 0.8, 4.0, gentler).label, "klinotaxis");   // but past -0.2
  for (const auto& name : behavior_criterion_names()) {
    BehaviorCriteria c;
    set_behavior_criterion(c, name, 7.5);
    EXPECT_EQ(behavior_criterion(c, name), 7.5) << name;
  }
  EXPECT_EQ(behavior_criterion_names().size(), 6u);  // every field but the task's success_radius
}

TEST(BehaviorCriteriaByName, RefuseAnUnknownNameAndANonPositiveValue) {
  BehaviorCriteria c;
  EXPECT_THROW(set_behavior_criterion(c, "success_radius", 10.0), Error);
  EXPECT_THROW(set_behavior_criterion(c, "far_distance", 0.0), Error);
  EXPECT_THROW(set_behavior_criterion(c, "far_distance", std::nan("")), Error);
  EXPECT_EQ(c.far_distance, BehaviorCriteria{}.far_distance);
}

}  // namespace
}  // namespace evodyn
