#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/body/insect_generator.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/tasks/walker/body.hpp"
#include "support/experiments.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

const fs::path kShipped = fs::path(EVODYN_SOURCE_DIR) / "mjcf" / "insect.xml";

class BodyGenerator : public ::testing::Test {
 protected:
  void SetUp() override {
    shipped_ = read_file(kShipped);
  }

  fs::path write(const std::string& name, const InsectVariation& variation) {
    const fs::path path = dir_ / name;
    write_file_atomically(path, generate_insect(shipped_, "insect.xml", variation));
    return path;
  }

  static std::unique_ptr<testing::TestTask> walker_on(const fs::path& model) {
    Config config = evodyn::testing::defaults("walker");
    config.set("task.model", model.string());
    return evodyn::testing::make_task(config);
  }

  // Error of a random genome (drawn from `seed`) with the evaluation's draws from the same seed.
  static double error_of(testing::TestTask& task, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<double> params;
    for (const auto& spec : task.parameters()) {
      const Interval range = KindRanges{}.of(spec.kind);
      params.push_back(rng.uniform(range.lo, range.hi));
    }
    return task.evaluate(params, rng);
  }

  static std::vector<double> body_pos(const mjModel* m, const std::string& body) {
    const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
    EXPECT_GE(id, 0) << body;
    return {m->body_pos[3 * id], m->body_pos[3 * id + 1], m->body_pos[3 * id + 2]};
  }

  testing::ScratchFolder scratch_;
  const fs::path& dir_ = scratch_.path();
  std::string shipped_;
};

TEST_F(BodyGenerator, FourAndEightLeggedBodiesEvolveWithFiftyParameters) {
  for (const int per_side : {2, 4}) {
    const fs::path path = write("insect_" + std::to_string(per_side) + ".xml", {.legs_per_side = per_side});
    const auto task = walker_on(path);
    EXPECT_EQ(task->parameters().size(), 50u) << per_side;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const double f = error_of(*task, seed);
      EXPECT_TRUE(std::isfinite(f)) << per_side << " legs per side, seed " << seed;
      EXPECT_LE(f, task->worst_error());
    }
    const ModelPtr m = load_model(path.string());
    EXPECT_EQ(m->nu, 2 * per_side);
    EXPECT_EQ(m->nsensor, 2 * per_side);
    EXPECT_EQ(m->neq, 2 * per_side);
  }
}

TEST_F(BodyGenerator, HipsAreSpacedEvenlyOverTheTemplateSpan) {
  const ModelPtr m = load_model(write("eight.xml", {.legs_per_side = 4}).string());
  const double expected_x[] = {12.5, 12.5 - 25.0 / 3, -12.5 + 25.0 / 3, -12.5};
  for (int segment = 1; segment <= 4; ++segment) {
    const auto left = body_pos(m.get(), "leg_L" + std::to_string(segment));
    const auto right = body_pos(m.get(), "leg_R" + std::to_string(segment));
    EXPECT_NEAR(left[0], expected_x[segment - 1], 1e-12);
    EXPECT_NEAR(right[0], expected_x[segment - 1], 1e-12);
    EXPECT_DOUBLE_EQ(left[1], 5.0);
    EXPECT_DOUBLE_EQ(right[1], -5.0);
  }
}

TEST_F(BodyGenerator, LongerLegsReachFurtherAndStillEvaluate) {
  const fs::path path = write("long.xml", {.leg_length = 20.0});
  const ModelPtr m = load_model(path.string());
  for (const char* foot : {"foot_L1", "foot_R3"}) {
    const auto pos = body_pos(m.get(), foot);
    EXPECT_NEAR(std::hypot(pos[0], pos[1], pos[2]), 20.0, 1e-12) << foot;
  }
  const auto task = walker_on(path);
  EXPECT_EQ(task->parameters().size(), 50u);
  const auto shipped = walker_on(kShipped);
  int differing = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double f = error_of(*task, seed);
    EXPECT_TRUE(std::isfinite(f));
    differing += f != error_of(*shipped, seed);
  }
  EXPECT_GT(differing, 0) << "the leg length had no effect on any walk";
}

TEST_F(BodyGenerator, ShippedValuesRegenerateTheShippedInsect) {
  const InsectVariation same{.legs_per_side = 3, .leg_length = 15.0, .hip_spacing = 12.5, .hip_width = 10.0,
                             .torso_mass = 1.0, .velocity_decay = 0.1, .foot_mass = 1e-6,
                             .hip_range = 0.5235987756};
  const auto regenerated = walker_on(write("same.xml", same));
  const auto unvaried = walker_on(write("unvaried.xml", {}));
  const auto shipped = walker_on(kShipped);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const double expected = error_of(*shipped, seed);
    EXPECT_EQ(error_of(*regenerated, seed), expected) << seed;
    EXPECT_EQ(error_of(*unvaried, seed), expected) << seed;
  }
}

struct LegDynamics {
  double gear, armature, damping;
};

LegDynamics leg_dynamics(const mjModel* m, const std::string& label) {
  const int hip = mj_name2id(m, mjOBJ_JOINT, ("hip_" + label).c_str());
  const int motor = mj_name2id(m, mjOBJ_ACTUATOR, ("swing_" + label).c_str());
  return {m->actuator_gear[6 * motor], m->dof_armature[m->jnt_dofadr[hip]], m->dof_damping[m->jnt_dofadr[hip]]};
}

// Beer's LeggedAgent: thrust 0.05 per unit command, swing acceleration 0.5 x 0.05, no swing
// damping, no velocity decay. The shipped leg: gear 5 over length 15, armature 10, damping 5.
TEST_F(BodyGenerator, LegDynamicsSetEachQuantityAndKeepTheOthers) {
  const ModelPtr beer = load_model(
      write("beer.xml", {.velocity_decay = 0.0, .stance_force = 0.05, .swing_acceleration = 0.025, .swing_speed = 0.0})
          .string());
  for (const char* label : {"L1", "R3"}) {
    const LegDynamics leg = leg_dynamics(beer.get(), label);
    EXPECT_NEAR(leg.gear, 0.75, 1e-12) << label;
    EXPECT_NEAR(leg.armature, 30.0, 1e-9) << label;
    EXPECT_EQ(leg.damping, 0.0) << label;
  }
  EXPECT_EQ(beer->dof_damping[beer->jnt_dofadr[mj_name2id(beer.get(), mjOBJ_JOINT, "torso_x")]], 0.0);
  EXPECT_NEAR(InsectLayout::from_model(beer.get(), "beer.xml").legs[0].thrust_gain, 0.05, 1e-12);

  // Only the swing slowed: the gear (and so the thrust) and the terminal speed 1 stay.
  const LegDynamics slow = leg_dynamics(load_model(write("slow.xml", {.swing_acceleration = 0.025}).string()).get(), "L2");
  EXPECT_DOUBLE_EQ(slow.gear, 5.0);
  EXPECT_NEAR(slow.armature, 200.0, 1e-9);
  EXPECT_DOUBLE_EQ(slow.damping, 5.0);
  // Only the thrust: acceleration 0.5 and terminal speed 1 are kept under the new gear.
  const LegDynamics weak = leg_dynamics(load_model(write("weak.xml", {.stance_force = 0.05}).string()).get(), "R2");
  EXPECT_NEAR(weak.gear, 0.75, 1e-12);
  EXPECT_NEAR(weak.gear / weak.armature, 0.5, 1e-12);
  EXPECT_NEAR(weak.gear / weak.damping, 1.0, 1e-12);
  // Longer legs with the same stance force get a larger gear.
  const LegDynamics longer =
      leg_dynamics(load_model(write("long.xml", {.leg_length = 20.0, .stance_force = 0.05}).string()).get(), "L3");
  EXPECT_NEAR(longer.gear, 1.0, 1e-12);
}

TEST_F(BodyGenerator, MassesAndRangeReachTheModel) {
  const ModelPtr m = load_model(
      write("heavy.xml", {.hip_width = 14.0, .torso_mass = 2.5, .velocity_decay = 0.15, .foot_mass = 0.1,
                          .hip_range = 0.7})
          .string());
  EXPECT_NEAR(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "torso")], 2.5, 1e-12);
  EXPECT_NEAR(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "foot_R2")], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "torso_x")]], 0.15);
  const int hip = mj_name2id(m.get(), mjOBJ_JOINT, "hip_L3");
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * hip], -0.7);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * hip + 1], 0.7);
  EXPECT_DOUBLE_EQ(body_pos(m.get(), "leg_L2")[1], 7.0);
  EXPECT_DOUBLE_EQ(body_pos(m.get(), "leg_R2")[1], -7.0);
}

TEST_F(BodyGenerator, EveryElementNamingALegIsCloned) {
  // A contact exclude per leg must follow the leg count like the motors do.
  std::string with_excludes = shipped_;
  std::string excludes = "<contact>";
  for (const char* label : {"L1", "L2", "L3", "R1", "R2", "R3"})
    excludes += std::string("<exclude name=\"no_contact_") + label + "\" body1=\"torso\" body2=\"foot_" + label + "\"/>";
  excludes += "</contact>";
  with_excludes.replace(with_excludes.find("<actuator>"), 0, excludes);
  const std::string xml = generate_insect(with_excludes, "excludes.xml", {.legs_per_side = 4});
  const ModelPtr m = load_model_from_string(xml, "excludes.xml");
  EXPECT_EQ(m->nexclude, 8);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_EXCLUDE, "no_contact_R4"), 0);
}

TEST_F(BodyGenerator, SegmentLengthsOverrideTheLengthOfEveryLeg) {
  InsectVariation variation{.leg_length = 12.0};
  variation.segment_leg_length = {{1, 18.0}};
  const ModelPtr m = load_model_from_string(generate_insect(shipped_, "insect.xml", variation), "segments.xml");
  EXPECT_DOUBLE_EQ(body_pos(m.get(), "foot_L1")[1], 18.0);
  EXPECT_DOUBLE_EQ(body_pos(m.get(), "foot_R1")[1], -18.0);
  EXPECT_DOUBLE_EQ(body_pos(m.get(), "foot_L2")[1], 12.0);
  variation.segment_leg_length = {{4, 18.0}};
  EXPECT_THROW(generate_insect(shipped_, "insect.xml", variation), Error) << "the insect has 3 segments";
}

// mjcf/leg.xml has its one leg on the right: the left side stays without legs.
TEST_F(BodyGenerator, ATemplateWithLegsOnOneSideVariesThem) {
  const std::string leg = read_file(fs::path(EVODYN_SOURCE_DIR) / "mjcf" / "leg.xml");
  const ModelPtr m = load_model_from_string(generate_insect(leg, "leg.xml", {.leg_length = 12.0}), "leg_12.xml");
  EXPECT_DOUBLE_EQ(body_pos(m.get(), "foot_R1")[1], -12.0);
  EXPECT_LT(mj_name2id(m.get(), mjOBJ_BODY, "leg_L1"), 0);
}

TEST_F(BodyGenerator, BadTemplatesAndOptionsAreOneLineErrors) {
  auto message_of = [&](const std::string& xml, const InsectVariation& v) -> std::string {
    try {
      generate_insect(xml, "broken.xml", v);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  std::string no_l1 = shipped_;
  no_l1.replace(no_l1.find("\"leg_L1\""), 8, "\"leg_X1\"");
  EXPECT_NE(message_of(no_l1, {}).find("leg_L1"), std::string::npos);
  EXPECT_NE(message_of(shipped_, {.leg_length = -1.0}).find("--leg-length"), std::string::npos);
  EXPECT_NE(message_of(shipped_, {.velocity_decay = -0.1}).find("--velocity-decay"), std::string::npos);
  EXPECT_NE(message_of(shipped_, {.stance_force = 0.0}).find("--stance-force"), std::string::npos);
  EXPECT_NE(message_of(shipped_, {.swing_acceleration = -1.0}).find("--swing-acceleration"), std::string::npos);
  EXPECT_NE(message_of(shipped_, {.swing_speed = -1.0}).find("--swing-speed"), std::string::npos);
  std::string no_slide = shipped_;
  no_slide.replace(no_slide.find("\"torso_x\""), 9, "\"torso_q\"");
  EXPECT_NE(message_of(no_slide, {.velocity_decay = 0.2}).find("torso_x"), std::string::npos);
  EXPECT_NE(message_of(shipped_, {.legs_per_side = 0}).find("--legs"), std::string::npos);
  EXPECT_NE(message_of(shipped_, {.legs_per_side = 6}).find("--legs"), std::string::npos);
  EXPECT_NE(message_of("<mujoco><worldbody>", {}).find("broken.xml: not valid XML"), std::string::npos);
  std::string two_legs = shipped_;
  two_legs.replace(two_legs.find("<actuator>"), 0, "<contact><exclude body1=\"foot_L1\" body2=\"foot_R1\"/></contact>");
  EXPECT_NE(message_of(two_legs, {}).find("several legs"), std::string::npos);
  for (const std::string& m : {message_of(no_l1, {}), message_of(two_legs, {})})
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

}  // namespace
}  // namespace evodyn
