// The insect body: stance legs that follow their planted feet, the stance thrust, swings that
// move only their legs, the speed cap, static stability, what a fallen body's planted legs do,
// one-legged support, dt convergence and the naming convention's errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <regex>

#include "evodyn/base/error.hpp"
#include "evodyn/base/rng.hpp"
#include "evodyn/sim/foot_pin.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/tasks/walker/body.hpp"

namespace evodyn {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool in_tripod_a(const std::string& label) { return label == "L1" || label == "R2" || label == "L3"; }

// A scripted tripod gait: each tripod stands for half a period plus an overlap in
// which all six feet are down, pushing back; the swinging tripod is steered to a
// forward angle. Commands depend only on time and leg angles, so halving the
// step changes nothing but the integration error.
struct TripodRun {
  double distance = 0.0;
  bool always_stable = true;
  double worst_pin_drift = 0.0;  // largest distance of a down foot from where it touched down
  std::vector<double> end_state;  // qpos, then qvel, where the walk ends
};

TripodRun scripted_tripod(double dt, double duration, FallenStance fallen = FallenStance::Hold) {
  ModelPtr model = load_model("insect.xml");
  InsectBody body(model.get(), InsectLayout::from_model(model.get(), "insect.xml"), dt, fallen);
  TripodRun run;
  const int legs = body.leg_count();
  std::vector<double> angles(legs);
  for (int i = 0; i < legs; ++i) angles[i] = in_tripod_a(body.layout().legs[i].label) ? 0.3 : -0.3;
  body.reset(angles);
  const double period = 8.0, overlap = 1.0, swing_target = 0.2;
  std::vector<std::array<double, 3>> touchdown(legs);
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    const double phase = std::fmod(body.time() + 1e-9, period);
    for (int i = 0; i < legs; ++i) {
      const bool a = in_tripod_a(body.layout().legs[i].label);
      const double t = a ? phase : std::fmod(phase + period / 2, period);
      const bool down = t < period / 2 + overlap;
      body.refresh_kinematics();  // as an observer that draws the feet
      const double* site = body.data()->site_xpos + 3 * body.layout().legs[i].foot_site;
      if (down && !body.foot_down(i)) std::copy_n(site, 3, touchdown[i].begin());
      if (down && body.foot_down(i))
        run.worst_pin_drift = std::max(run.worst_pin_drift, std::hypot(site[0] - touchdown[i][0], site[1] - touchdown[i][1],
                                                                       site[2] - touchdown[i][2]));
      body.set_foot(i, down);
      body.set_command(i, down ? -0.15 : std::clamp(2.0 * (swing_target - body.leg_angle(i)), -1.0, 1.0));
    }
    if (!body.stable()) run.always_stable = false;
    body.step();
  }
  run.distance = body.body_x();
  const mjData* d = body.data();
  run.end_state.assign(d->qpos, d->qpos + body.model()->nq);
  run.end_state.insert(run.end_state.end(), d->qvel, d->qvel + body.model()->nv);
  return run;
}

TEST(WalkerBody, ScriptedTripodWalksForwardTheSameAtHalfTheStep) {
  const TripodRun coarse = scripted_tripod(0.1, 200.0);
  const TripodRun fine = scripted_tripod(0.05, 200.0);
  EXPECT_TRUE(coarse.always_stable);
  EXPECT_GT(coarse.distance, 100.0);
  EXPECT_NEAR(coarse.distance, fine.distance, 0.01 * std::abs(fine.distance));
}

TEST(WalkerBody, PinnedFootStaysPutWhileTheBodyMoves) {
  const TripodRun run = scripted_tripod(0.1, 100.0);
  EXPECT_GT(run.distance, 50.0);
  EXPECT_LT(run.worst_pin_drift, 1e-9);
}

InsectBody shipped_insect(FallenStance fallen = FallenStance::Hold) {
  ModelPtr model = load_model("insect.xml");
  return InsectBody(model.get(), InsectLayout::from_model(model.get(), "insect.xml"), 0.0, fallen);
}

// One step of a supported tripod from rest at command c: the torso's implicit Euler step with
// the three thrusts gear * c / length (5 / 15 each) against the damping of torso_x (0.1).
TEST(WalkerBody, StanceThrustIsTheHipTorqueOverTheLegLength) {
  InsectBody body = shipped_insect();
  std::vector<double> straight(body.leg_count(), 0.0);
  body.reset(straight);
  for (int i = 0; i < body.leg_count(); ++i) {
    body.set_foot(i, in_tripod_a(body.layout().legs[i].label));
    body.set_command(i, -0.5);
  }
  body.step();
  const double force = 3 * (5.0 / 15.0) * 0.5, dt = 0.1, damping = 0.1, mass = 1.0;
  EXPECT_NEAR(body.body_velocity(), dt * force / (mass + dt * damping), 1e-5);
  EXPECT_NEAR(body.body_x(), dt * body.body_velocity(), 1e-12);
}

// The paper: a swinging leg's forces "serve only to swing that leg".
TEST(WalkerBody, SwingingLegsDoNotPushTheBody) {
  InsectBody body = shipped_insect();
  std::vector<double> back(body.leg_count(), -kPi / 6);
  std::vector<double> straight(body.leg_count(), 0.0);
  body.reset(straight);
  for (int i = 0; i < body.leg_count(); ++i) body.set_foot(i, in_tripod_a(body.layout().legs[i].label));
  for (int k = 0; k < 20; ++k) {
    for (int i = 0; i < body.leg_count(); ++i)
      body.set_command(i, in_tripod_a(body.layout().legs[i].label) ? 0.0 : (k < 10 ? 1.0 : -1.0));
    body.step();
  }
  ASSERT_TRUE(body.stable());
  EXPECT_NE(body.leg_angle(3), 0.0) << "R1 swung";
  EXPECT_LT(std::abs(body.body_x()), 1e-4) << "a tripod pushing at full command goes ~0.3 in the same time";
}

// Beer's maximum body velocity: six legs pushing from their forward limit reach it and stop there.
TEST(WalkerBody, SpeedIsCappedAtMaxSpeed) {
  InsectBody body = shipped_insect();
  std::vector<double> forward(body.leg_count(), kPi / 6);
  body.reset(forward);
  double fastest = 0.0;
  for (int i = 0; i < body.leg_count(); ++i) {
    body.set_foot(i, true);
    body.set_command(i, -1.0);
  }
  for (int k = 0; k < 40; ++k) {
    body.step();
    fastest = std::max(fastest, body.body_velocity());
  }
  EXPECT_EQ(fastest, body.layout().max_speed);
}

// Beer's angle limits stop a swing dead; MuJoCo's soft limit would let it overshoot.
TEST(WalkerBody, SwingStopsDeadAtTheEndOfItsRange) {
  InsectBody body = shipped_insect();
  std::vector<double> straight(body.leg_count(), 0.0);
  body.reset(straight);
  for (int i = 0; i < body.leg_count(); ++i) body.set_command(i, 1.0);
  double widest = 0.0;
  for (int k = 0; k < 60; ++k) {
    body.step();
    widest = std::max(widest, body.leg_angle(0));
  }
  EXPECT_EQ(widest, body.layout().legs[0].angle_max);
  EXPECT_EQ(body.data()->qvel[body.layout().legs[0].hip_dof], 0.0);
}

// Feet down on a triangle that leaves the centre of mass outside: pushing moves nothing.
TEST(WalkerBody, UnsupportedBodyDoesNotMove) {
  ModelPtr model = load_model("insect.xml");
  InsectBody body(model.get(), InsectLayout::from_model(model.get(), "insect.xml"));
  std::vector<double> back(body.leg_count(), -kPi / 6);  // every leg fully back: tripod far behind the centre
  body.reset(back);
  for (int i = 0; i < body.leg_count(); ++i) {
    const bool tripod = in_tripod_a(body.layout().legs[i].label);
    body.set_foot(i, tripod);
    body.set_command(i, tripod ? 1.0 : 0.0);  // pushing back into range would drive the body backward
  }
  ASSERT_FALSE(body.stable());
  for (int k = 0; k < 100; ++k) body.step();
  EXPECT_EQ(body.body_x(), 0.0);
  EXPECT_EQ(body.body_velocity(), 0.0);

  // The same legs straight out support it, and the same push moves it.
  std::vector<double> straight(body.leg_count(), 0.0);
  body.reset(straight);
  for (int i = 0; i < body.leg_count(); ++i) {
    body.set_foot(i, in_tripod_a(body.layout().legs[i].label));
    body.set_command(i, in_tripod_a(body.layout().legs[i].label) ? -1.0 : 0.0);
  }
  ASSERT_TRUE(body.stable());
  for (int k = 0; k < 20; ++k) body.step();
  EXPECT_GT(body.body_x(), 1.0);
}

// Six feet planted straight out: the front pair sits at x = 12.5, the polygon's front edge. The
// body pushes, coasts past the legs' range, and falls as its centre of mass crosses that edge:
// it stops there, velocity zero, rather than ending a step beyond it.
TEST(WalkerBody, ABodyThatLeavesItsPolygonStopsWhereItCrossed) {
  ModelPtr model = load_model("insect.xml");
  InsectBody body(model.get(), InsectLayout::from_model(model.get(), "insect.xml"));
  body.reset(std::vector<double>(body.leg_count(), 0.0));
  for (int i = 0; i < body.leg_count(); ++i) {
    body.set_foot(i, true);
    body.set_command(i, -1.0);
  }
  int falls = 0;
  for (int k = 0; k < 400; ++k) {
    body.step();
    EXPECT_TRUE(!body.walked_supported() || body.stable()) << "a supported step ended outside the polygon at " << k;
    falls += !body.walked_supported();
    EXPECT_LE(body.body_x(), 12.5) << k;
  }
  EXPECT_GT(falls, 0);
  EXPECT_NEAR(body.body_x(), 12.5, 6.0 * body.dt() / 4096);
  EXPECT_NEAR(body.body_velocity(), 0.0, 1e-6);  // what the stance legs' near-massless segments leave
}

// Every leg fully back with tripod L1, R2, L3 down: the centre of mass lies ahead of the triangle,
// so the body has fallen. The tripod is commanded forward, the others not at all.
InsectBody fallen_tripod(FallenStance fallen) {
  InsectBody body = shipped_insect(fallen);
  body.reset(std::vector<double>(body.leg_count(), -kPi / 6));
  for (int i = 0; i < body.leg_count(); ++i) {
    const bool tripod = in_tripod_a(body.layout().legs[i].label);
    body.set_foot(i, tripod);
    body.set_command(i, tripod ? 1.0 : 0.0);
  }
  return body;
}

// Today's rule: the fallen body's planted legs wait with it, whatever their command.
TEST(WalkerBody, AFallenBodysPlantedLegsHoldTheirAngles) {
  InsectBody body = fallen_tripod(FallenStance::Hold);
  ASSERT_FALSE(body.stable());
  for (int k = 0; k < 50; ++k) body.step();
  for (int i = 0; i < body.leg_count(); ++i) EXPECT_NEAR(body.leg_angle(i), -kPi / 6, 1e-12) << i;
  EXPECT_EQ(body.body_x(), 0.0);
  EXPECT_FALSE(body.stable());
}

// Sliding feet: the planted legs turn forward under their command while the body stays where it
// fell; the feet, still down, go with them and carry the polygon round the centre of mass.
TEST(WalkerBody, AFallenBodysPlantedLegsSlideUnderTheirCommand) {
  InsectBody body = fallen_tripod(FallenStance::Slide);
  ASSERT_FALSE(body.stable());
  std::vector<double> start(body.leg_count());
  for (int i = 0; i < body.leg_count(); ++i) start[i] = body.leg_angle(i);
  int steps = 0;
  for (; !body.stable() && steps < 100; ++steps) {
    body.step();
    EXPECT_EQ(body.body_x(), 0.0) << steps;
    EXPECT_EQ(body.body_velocity(), 0.0) << steps;
  }
  ASSERT_TRUE(body.stable()) << "the slid feet count for support";
  EXPECT_GT(steps, 1);
  body.refresh_kinematics();
  for (int i = 0; i < body.leg_count(); ++i) {
    const LegLayout& leg = body.layout().legs[i];
    if (!in_tripod_a(leg.label)) {
      EXPECT_NEAR(body.leg_angle(i), start[i], 1e-9) << leg.label << " is up and uncommanded";
      continue;
    }
    EXPECT_TRUE(body.foot_down(i)) << leg.label;
    EXPECT_GT(body.leg_angle(i), start[i] + 0.1) << leg.label;
    const double* site = body.data()->site_xpos + 3 * leg.foot_site;
    const double* anchor = pin_anchor(body.model(), leg.pin);
    EXPECT_LT(std::hypot(site[0] - anchor[0], site[1] - anchor[1], site[2] - anchor[2]), 1e-9) << leg.label;
  }
}

// Two feet support nothing, so the body never stands again: its sliding legs swing on to the end
// of their range and stop there dead, as a swinging leg does.
TEST(WalkerBody, ASlidingLegStopsAtTheEndOfItsRange) {
  InsectBody body = shipped_insect(FallenStance::Slide);
  body.reset(std::vector<double>(body.leg_count(), 0.0));
  body.set_foot(0, true);  // L1
  body.set_foot(3, true);  // R1
  body.set_command(0, 1.0);
  body.set_command(3, -1.0);
  for (int k = 0; k < 100; ++k) {
    body.step();
    ASSERT_FALSE(body.stable());
  }
  const LegLayout& l1 = body.layout().legs[0];
  const LegLayout& r1 = body.layout().legs[3];
  EXPECT_EQ(body.leg_angle(0), l1.angle_max);
  EXPECT_EQ(body.leg_angle(3), r1.angle_min);
  EXPECT_EQ(body.data()->qvel[l1.hip_dof], 0.0);
  EXPECT_TRUE(body.foot_down(0) && body.foot_down(3));
  EXPECT_EQ(body.body_x(), 0.0);
  EXPECT_EQ(body.body_velocity(), 0.0);
}

// A body that never falls walks the same under either rule, to the last bit.
TEST(WalkerBody, ASupportedWalkIsTheSameUnderEitherFallenStance) {
  const TripodRun hold = scripted_tripod(0.1, 100.0, FallenStance::Hold);
  const TripodRun slide = scripted_tripod(0.1, 100.0, FallenStance::Slide);
  ASSERT_TRUE(hold.always_stable);
  EXPECT_GT(hold.distance, 50.0);
  EXPECT_EQ(hold.end_state, slide.end_state);
}

TEST(WalkerBody, OneLegMovesTheBodyOnlyWhileItsFootIsDown) {
  ModelPtr model = load_model("leg.xml");
  InsectBody body(model.get(), InsectLayout::from_model(model.get(), "leg.xml"));
  ASSERT_EQ(body.leg_count(), 1);
  std::vector<double> forward{kPi / 6};
  body.reset(forward);
  body.set_command(0, -1.0);
  for (int k = 0; k < 30; ++k) body.step();
  EXPECT_EQ(body.body_x(), 0.0) << "a foot in the air swings the leg, not the body";
  EXPECT_LT(body.leg_angle(0), 0.0);

  body.reset(forward);
  body.set_foot(0, true);
  body.set_command(0, -1.0);
  double last = body.body_x();
  for (int k = 0; k < 30; ++k) {
    body.step();
    EXPECT_GT(body.body_x(), last);
    last = body.body_x();
  }
  body.set_foot(0, false);
  for (int k = 0; k < 5; ++k) body.step();
  EXPECT_EQ(body.body_x(), last) << "lifting the only foot is a fall: the body stops";
}

// Feet flipped at random with random commands: MuJoCo stays quiet, the body never
// moves while unsupported, and stays within reach of its feet.
TEST(WalkerBody, RandomFootFlippingStaysWellBehaved) {
  ModelPtr model = load_model("insect.xml");
  InsectBody body(model.get(), InsectLayout::from_model(model.get(), "insect.xml"));
  std::vector<double> zero(body.leg_count(), 0.0);
  body.reset(zero);
  Rng rng(17);
  const std::size_t warnings_before = mujoco_warning_count();
  for (int k = 0; k < 5000; ++k) {
    for (int i = 0; i < body.leg_count(); ++i) {
      if (rng.uniform() < 0.05) body.set_foot(i, !body.foot_down(i));
      body.set_command(i, rng.uniform(-1.0, 1.0));
    }
    const bool supported = body.stable();
    const double before = body.body_x();
    ASSERT_NO_THROW(body.step());
    if (!supported) ASSERT_EQ(body.body_x(), before);
  }
  EXPECT_EQ(mujoco_warning_count(), warnings_before);
  EXPECT_LT(std::abs(body.body_x()), 1e4);
}

std::string insect_xml() {
  std::ifstream in(std::string(EVODYN_SOURCE_DIR) + "/mjcf/insect.xml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(WalkerBody, MissingPinIsNamed) {
  const std::string edited = std::regex_replace(insect_xml(), std::regex("<connect name=\"pin_R2\"[^>]*>"), "");
  ModelPtr model = load_model_from_string(edited, "edited.xml");
  try {
    InsectLayout::from_model(model.get(), "edited.xml");
    FAIL() << "a model without pin_R2 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pin_R2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("edited.xml"), std::string::npos) << e.what();
  }
}

TEST(WalkerBody, LayoutFollowsTheNames) {
  ModelPtr model = load_model("insect.xml");
  const InsectLayout layout = InsectLayout::from_model(model.get(), "insect.xml");
  EXPECT_EQ(layout.labels(), (std::vector<std::string>{"L1", "L2", "L3", "R1", "R2", "R3"}));
  // Crossbody L1-R1, L2-R2, L3-R3; intersegmental L1-L2, L2-L3, R1-R2, R2-R3.
  EXPECT_EQ(layout.crossbody, (std::vector<std::pair<int, int>>{{0, 3}, {1, 4}, {2, 5}}));
  EXPECT_EQ(layout.intersegmental, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {3, 4}, {4, 5}}));
  EXPECT_NEAR(layout.legs[0].angle_max, kPi / 6, 1e-9);
}

}  // namespace
}  // namespace evodyn
