// The chemotaxis world and agent: architecture sizes, the field's span, the body's motion
// under fixed motor outputs, mirror symmetry and reproducible scoring.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "evodyn/tasks/chemotaxis/task.hpp"
#include "support/experiments.hpp"

namespace evodyn {
namespace {

Config chemotaxis_config(const std::string& architecture = "bilateral6") {
  Config config = evodyn::testing::defaults("chemotaxis");
  config.set("task.architecture", architecture);
  return config;
}

std::vector<double> random_parameters(const Config& config, std::uint64_t seed) {
  const auto task = evodyn::testing::make_task(config);
  const Encoding encoding = make_encoding(config, task->parameters());
  Rng rng(seed);
  Bits bits(encoding.bit_count());
  for (auto& b : bits) b = rng.bit();
  return encoding.decode(bits);
}

// A single-sensor network that ignores its sensor and holds each motor output at 0 or 1
// through a huge threshold (sigma saturates exactly in double precision).
std::vector<double> fixed_motor_parameters(bool left_on, bool right_on) {
  const int n = 5;
  std::vector<double> p(2 * n + n * n, 0.0);
  for (int i = 0; i < n; ++i) p[i] = 1.0;  // time constants
  p[n + 1] = left_on ? -1000.0 : 1000.0;
  p[n + 2] = right_on ? -1000.0 : 1000.0;
  return p;
}

TEST(Chemotaxis, BilateralArchitectureHas24ParametersIn96Bits) {
  const Config config = chemotaxis_config();
  const auto task = evodyn::testing::make_task(config);
  const Encoding encoding = make_encoding(config, task->parameters());
  EXPECT_EQ(encoding.param_count(), 24u);
  EXPECT_EQ(encoding.bit_count(), 96u);
  int taus = 0, thetas = 0, weights = 0;
  for (const auto& p : task->parameters()) {
    taus += p.kind == ParamKind::TimeConstant;
    thetas += p.kind == ParamKind::Threshold;
    weights += p.kind == ParamKind::Weight;
  }
  EXPECT_EQ(taus, 3);
  EXPECT_EQ(thetas, 3);
  EXPECT_EQ(weights, 18);
}

TEST(Chemotaxis, SingleSensorArchitecturesAreFullyFree) {
  EXPECT_EQ(evodyn::testing::make_task(chemotaxis_config("single5"))->parameters().size(), 5u + 5u + 25u);
  EXPECT_EQ(evodyn::testing::make_task(chemotaxis_config("single6"))->parameters().size(), 6u + 6u + 36u);
}

TEST(Chemotaxis, BilateralNetworkIsMirrorSymmetric) {
  const Config config = chemotaxis_config();
  Ctrnn net;
  build_chemotaxis_network(ChemotaxisArchitecture::Bilateral6, random_parameters(config, 3), net);
  auto mirror = [](int i) { return i ^ 1; };
  for (int a = 0; a < 6; ++a) {
    EXPECT_EQ(net.time_constant(a), net.time_constant(mirror(a)));
    EXPECT_EQ(net.threshold(a), net.threshold(mirror(a)));
    for (int b = 0; b < 6; ++b) EXPECT_EQ(net.weight(a, b), net.weight(mirror(a), mirror(b)));
  }
  // 18 free weights: the 36 connections fall into exactly 18 mirror pairs of distinct values.
  std::set<double> distinct;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) distinct.insert(net.weight(a, b));
  EXPECT_LE(distinct.size(), 18u);
}

TEST(Chemotaxis, FieldSpansFiveDecadesFromCentreToFarthestCorner) {
  const ChemotaxisModel model(chemotaxis_config());
  const ChemotaxisArena& a = model.arena();
  const ChemicalField& field = model.field();
  EXPECT_DOUBLE_EQ(field.intensity(a.patch_x, a.patch_y), 1.0);
  EXPECT_NEAR(field.intensity(a.half_width, a.half_width) / 1e-5, 1.0, 1e-9);
  EXPECT_NEAR(field.core_radius, 0.973, 5e-4);  // the calibration of the design notes
  // Inverse square far from the core: doubling the distance quarters the intensity.
  EXPECT_NEAR(field.intensity(100, 0) / field.intensity(200, 0), 4.0, 1e-3);
  // The log transform maps the span onto [0, gain].
  const SensorModel& s = model.sensor_model();
  EXPECT_NEAR(s.input(1.0), s.gain, 1e-12);
  EXPECT_NEAR(s.input(1e-5), 0.0, 1e-12);
}

TEST(Chemotaxis, ZeroMotorOutputStaysPut) {
  const ChemotaxisModel model(chemotaxis_config("single5"));
  ChemotaxisAgent agent(model);
  agent.set_parameters(fixed_motor_parameters(false, false));
  agent.reset({50, -30, 0.3}, std::vector<double>(5, 0.0));
  for (int s = 0; s < 200; ++s) agent.step();
  EXPECT_DOUBLE_EQ(agent.x(), 50);
  EXPECT_DOUBLE_EQ(agent.y(), -30);
  EXPECT_DOUBLE_EQ(agent.heading(), 0.3);
}

TEST(Chemotaxis, EqualMotorsGoStraightAtTopSpeed) {
  const ChemotaxisModel model(chemotaxis_config("single5"));
  ChemotaxisAgent agent(model);
  const mjModel* m = agent.model();
  const double top_speed = 2 * m->actuator_gear[0] / m->dof_damping[0];
  EXPECT_NEAR(top_speed, 10.0, 1e-12);
  agent.set_parameters(fixed_motor_parameters(true, true));
  const double heading = 0.5;
  agent.reset({-100, -100, heading}, std::vector<double>(5, 0.0));
  for (int s = 0; s < 10; ++s) agent.step();
  const double x0 = agent.x(), y0 = agent.y();
  const int steps = 100;
  for (int s = 0; s < steps; ++s) agent.step();
  const double dx = agent.x() - x0, dy = agent.y() - y0;
  EXPECT_NEAR(std::hypot(dx, dy) / (steps * agent.dt()), top_speed, 1e-6);
  EXPECT_NEAR(std::atan2(dy, dx), heading, 1e-9);
  EXPECT_NEAR(agent.heading(), heading, 1e-9);
}

TEST(Chemotaxis, StrongerMotorTurnsTowardTheWeakerSide) {
  for (bool right_on : {true, false}) {
    const ChemotaxisModel model(chemotaxis_config("single5"));
    ChemotaxisAgent agent(model);
    const mjModel* m = agent.model();
    // One motor on: torque = gear * half the motor separation, over the hinge damping.
    const double lever = std::abs(m->site_pos[3 * mj_name2id(m, mjOBJ_SITE, "motor_left") + 1]);
    const double turn_rate = m->actuator_gear[0] * lever / m->dof_damping[2];
    agent.set_parameters(fixed_motor_parameters(!right_on, right_on));
    agent.reset({0, 0, 0}, std::vector<double>(5, 0.0));
    for (int s = 0; s < 3; ++s) agent.step();
    // Right motor pushing turns the body counterclockwise, toward its left (weaker) side.
    const double sign = right_on ? 1.0 : -1.0;
    EXPECT_NEAR(agent.turn_rate(), sign * turn_rate, 1e-3 * turn_rate);
    EXPECT_GT(sign * agent.heading(), 0.0);
    EXPECT_GT(sign * agent.y(), 0.0);  // the path bends to that side too
  }
}

TEST(Chemotaxis, ArenaClampsTheCentreInside) {
  const ChemotaxisModel model(chemotaxis_config("single5"));
  ChemotaxisAgent agent(model);
  agent.set_parameters(fixed_motor_parameters(true, true));
  agent.reset({0, 0, 0}, std::vector<double>(5, 0.0));
  for (int s = 0; s < 400; ++s) agent.step();
  EXPECT_DOUBLE_EQ(agent.x(), agent.arena().limit());
  EXPECT_NEAR(agent.y(), 0.0, 1e-12);
}

TEST(Chemotaxis, MirroredStartGivesMirroredTrajectory) {
  const Config config = chemotaxis_config();
  const auto params = random_parameters(config, 11);
  const ChemotaxisModel model(config);
  ChemotaxisAgent agent(model), mirrored(model);
  agent.set_parameters(params);
  mirrored.set_parameters(params);
  const std::vector<double> states = {0.3, -0.7, 0.1, 0.9, -0.4, 0.2};
  std::vector<double> swapped(6);
  for (int i = 0; i < 6; ++i) swapped[i] = states[i ^ 1];
  // The patch sits on the x axis: mirroring about it flips y and heading.
  agent.reset({120, 60, 2.5}, states);
  mirrored.reset({120, -60, -2.5}, swapped);
  double moved = 0.0;
  for (int s = 0; s < 1000; ++s) {
    agent.step();
    mirrored.step();
    ASSERT_NEAR(agent.x(), mirrored.x(), 1e-9) << "step " << s;
    ASSERT_NEAR(agent.y(), -mirrored.y(), 1e-9) << "step " << s;
    ASSERT_NEAR(agent.heading(), -mirrored.heading(), 1e-9) << "step " << s;
    moved = std::max(moved, std::hypot(agent.x() - 120, agent.y() - 60));
  }
  EXPECT_GT(moved, 1.0);  // the comparison means something only if the agent moved
}

TEST(Chemotaxis, EvaluateIsDeterministicForASeed) {
  const Config config = chemotaxis_config();
  const auto params = random_parameters(config, 5);
  const auto task = evodyn::testing::make_task(config);
  Rng a(99), b(99), c(100);
  const double first = task->evaluate(params, a);
  EXPECT_EQ(first, task->evaluate(params, b));
  EXPECT_NE(first, task->evaluate(params, c));  // neuron states are random per trial
  EXPECT_GE(first, 0.0);
  EXPECT_LE(first, task->worst_error());
}

TEST(Chemotaxis, DefaultStartsAlternateCornersAndAxesAndFaceThePatchFromEverySide) {
  const Config config = chemotaxis_config();
  const ChemotaxisModel task(config);
  ASSERT_EQ(task.starts().size(), 8u);
  const double h = task.arena().half_width;
  const double degree = std::numbers::pi / 180;
  for (std::size_t k = 0; k < 8; ++k) {
    const auto& s = task.starts()[k];
    if (k % 2 == 0) {  // towards a corner, at 0.85 of the half-diagonal
      EXPECT_NEAR(std::abs(s.x), 0.85 * h, 1e-9) << k;
      EXPECT_NEAR(std::abs(s.y), std::abs(s.x), 1e-9) << k;
    } else {  // on an axis, at 0.3 of the half-diagonal
      EXPECT_NEAR(std::hypot(s.x, s.y), 0.3 * h * std::numbers::sqrt2, 1e-9) << k;
      EXPECT_NEAR(std::min(std::abs(s.x), std::abs(s.y)), 0.0, 1e-9) << k;
    }
    // Headings relative to the patch direction: 20, 65, 110, ... 335 degrees.
    const double relative = std::remainder(s.heading - std::atan2(-s.y, -s.x), 2 * std::numbers::pi);
    EXPECT_NEAR(relative, std::remainder((20.0 + 45.0 * k) * degree, 2 * std::numbers::pi), 1e-9) << k;
  }
  EXPECT_EQ(task.steps(), 1000);
}

TEST(Chemotaxis, GeneratedStartsBeyondTheArenaAreClampedInside) {
  Config config = chemotaxis_config();
  config.set("task.start_distance", std::vector<double>{1.2});
  const ChemotaxisModel task(config);
  const double limit = task.arena().limit();
  for (const auto& s : task.starts()) {
    EXPECT_LE(std::abs(s.x), limit + 1e-12);
    EXPECT_LE(std::abs(s.y), limit + 1e-12);
  }
  EXPECT_NEAR(std::abs(task.starts()[0].x), limit, 1e-12);  // the corner start sits on the clamp
}

TEST(Chemotaxis, AnEmptyStartDistanceListNamesTheKey) {
  Config config = chemotaxis_config();
  config.set("task.start_distance", std::vector<double>{});
  EXPECT_THROW(
      {
        try {
          const ChemotaxisModel task(config);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("task.start_distance"), std::string::npos);
          throw;
        }
      },
      Error);
}

TEST(Chemotaxis, MalformedStartsNameTheKey) {
  Config config = chemotaxis_config();
  config.set("task.starts", std::vector<double>{1, 2, 3, 4});
  try {
    const ChemotaxisModel task(config);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("task.starts"), std::string::npos);
  }
}

}  // namespace
}  // namespace evodyn
