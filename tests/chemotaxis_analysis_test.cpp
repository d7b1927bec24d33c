// Analyses of chemotaxis controllers: the clamp analysis on hand-made settling and
// oscillating networks, and the behaviour classes on synthetic and simulated paths.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "evodyn/analysis/chemotaxis_behavior.hpp"
#include "support/experiments.hpp"
#include "support/synthetic_paths.hpp"

namespace evodyn {
namespace {

constexpr int kSensors[] = {0, 1};

TEST(ChemotaxisClamp, FindsTheFixedPointOfASettlingNetwork) {
  Ctrnn net(6);
  for (int i = 0; i < 6; ++i) net.set_time_constant(i, 1.0);
  net.set_threshold(0, 0.5);
  net.set_threshold(1, -0.5);
  net.set_threshold(2, 1.0);
  net.set_threshold(3, -1.0);
  net.set_weight(0, 2, 2.0);
  net.set_weight(1, 3, -3.0);
  const double inputs[] = {0.7, 0.2};
  const std::vector<double> start(6, 0.0);
  const ClampResult r = clamp_network(net, kSensors, inputs, 2, 3, start, 0.1, ClampOptions{});
  // With no recurrence the fixed point is y_s = I_s, y_m = w * sigma(y_s - theta_s).
  const double left = sigmoid(2.0 * sigmoid(0.7 - 0.5) - 1.0);
  const double right = sigmoid(-3.0 * sigmoid(0.2 + 0.5) + 1.0);
  EXPECT_EQ(r.mode, "settled");
  EXPECT_NEAR(r.left.mean, left, 1e-9);
  EXPECT_NEAR(r.right.mean, right, 1e-9);
  EXPECT_EQ(r.period, 0.0);
}

// The classic two-neuron CTRNN oscillator (self-excitation 4.5, cross weights +-1) on the motors.
Ctrnn oscillator() {
  Ctrnn net(6);
  for (int i = 0; i < 6; ++i) net.set_time_constant(i, 1.0);
  net.set_weight(2, 2, 4.5);
  net.set_weight(3, 3, 4.5);
  net.set_weight(2, 3, -1.0);
  net.set_weight(3, 2, 1.0);
  net.set_threshold(2, 2.75);
  net.set_threshold(3, 1.75);
  return net;
}

TEST(ChemotaxisClamp, FindsThePeriodOfAnOscillatingNetwork) {
  const double dt = 0.05;
  const std::vector<double> start(6, 0.0);
  const double inputs[] = {0.0, 0.0};
  ClampOptions options;
  const ClampResult r = clamp_network(oscillator(), kSensors, inputs, 2, 3, start, dt, options);
  ASSERT_EQ(r.mode, "oscillating");
  EXPECT_GT(r.left.max - r.left.min, 0.5);
  // Check the period independently: one period later the output repeats, half a period
  // later it does not.
  Ctrnn net = oscillator();
  std::vector<double> out;
  const int transient = static_cast<int>(options.transient / dt);
  for (int s = 0; s < transient + 4000; ++s) {
    net.step(dt);
    if (s >= transient) out.push_back(net.output(2));
  }
  const int period_steps = static_cast<int>(std::lround(r.period / dt));
  double same = 0.0, half = 0.0;
  for (int i = 0; i + period_steps < static_cast<int>(out.size()); ++i) {
    same = std::max(same, std::abs(out[i + period_steps] - out[i]));
    half = std::max(half, std::abs(out[i + period_steps / 2] - out[i]));
  }
  EXPECT_LT(same, 0.05);
  EXPECT_GT(half, 0.3);
}

using testing::circle_trace;
using testing::path_trace;
using testing::test_arena;

TEST(ChemotaxisBehavior, ClassifiesTheFourNearPatchBehaviours) {
  const BehaviorCriteria c;
  const ChemotaxisArena arena = test_arena();
  EXPECT_EQ(classify_near_patch(path_trace(std::vector<double>(500, 4.0), std::vector<double>(500, -3.0)), arena, c).label,
            "stop");
  EXPECT_EQ(classify_near_patch(circle_trace(0, 0, 12, 5, 2000), arena, c).label, "orbit");
  EXPECT_EQ(classify_near_patch(circle_trace(12, 0, 5, 5, 2000), arena, c).label, "small circle");
  std::vector<double> x, y;
  for (int i = 0; i < 2000; ++i) {
    x.push_back(40.0 * std::asin(std::sin(0.01 * i)) / std::numbers::pi * 2);  // back and forth over +-40 px
    y.push_back(1.0);
  }
  const NearPatchBehavior patrol = classify_near_patch(path_trace(x, y), arena, c);
  EXPECT_EQ(patrol.label, "patrol");
  EXPECT_GE(patrol.crossings, 4);
  EXPECT_EQ(classify_near_patch(path_trace({100, 101, 102}, {0, 0, 0}), arena, c).label, "never arrived");
}

// Far from the patch (at x = 200), heading +y, so the patch lies to the agent's left.
ChemotaxisTrace turning_trace(double bias, double amplitude) {
  ChemotaxisTrace t = path_trace(std::vector<double>(1000, 200.0), std::vector<double>(1000, 0.0));
  for (std::size_t i = 0; i < t.time.size(); ++i) {
    t.heading[i] = std::numbers::pi / 2;
    t.turn_rate[i] = bias + amplitude * std::sin(2 * std::numbers::pi * t.time[i] / 4.0);
  }
  return t;
}

TEST(ChemotaxisBehavior, TellsKlinotaxisFromTropotaxis) {
  const BehaviorCriteria c;
  const ChemotaxisArena arena = test_arena();
  const ApproachBehavior klino = classify_approach(turning_trace(0.5, 2.0), arena, 0, 1000, c);
  EXPECT_EQ(klino.label, "klinotaxis");
  EXPECT_NEAR(klino.reversal_rate, 0.5, 0.03);  // two reversals per 4 time units
  EXPECT_GT(klino.bias, 0.0);
  const ApproachBehavior tropo = classify_approach(turning_trace(1.0, 0.0), arena, 0, 1000, c);
  EXPECT_EQ(tropo.label, "tropotaxis");
  EXPECT_DOUBLE_EQ(tropo.bias, 1.0);
  EXPECT_EQ(classify_approach(turning_trace(-1.0, 0.0), arena, 0, 1000, c).label, "other");
}

// Single-sensor network that ignores its sensor: both motors off, or both full on.
std::vector<double> fixed_motors(bool on) {
  std::vector<double> p(35, 0.0);
  for (int i = 0; i < 5; ++i) p[i] = 1.0;
  p[6] = p[7] = on ? -1000.0 : 1000.0;
  return p;
}

TEST(ChemotaxisBehavior, RemainsTellsStayingFromPassingThrough) {
  Config config = evodyn::testing::defaults("chemotaxis");
  config.set("task.architecture", std::string("single5"));
  config.set("task.duration", 4.0);
  const ChemotaxisModel model(config);
  ChemotaxisEpisode task(model);
  const BehaviorCriteria c;
  Rng rng(1);

  task.agent().set_parameters(fixed_motors(false));
  const TrialBehavior still = analyze_chemotaxis_trial(task, {5, 5, 0}, rng, c);
  EXPECT_TRUE(still.success);
  EXPECT_TRUE(still.remains);
  EXPECT_EQ(still.near_patch.label, "stop");

  // Straight through the patch at 10 px per time unit: 10 px past it at T = 4, 50 px at 2T.
  task.agent().set_parameters(fixed_motors(true));
  const TrialBehavior passing = analyze_chemotaxis_trial(task, {-30, 0, 0}, rng, c);
  EXPECT_TRUE(passing.success);
  EXPECT_FALSE(passing.remains);
  EXPECT_NEAR(passing.distance_at_duration, 10.0, 0.1);
  EXPECT_NEAR(passing.distance_at_twice, 50.0, 0.1);
}

}  // namespace
}  // namespace evodyn
