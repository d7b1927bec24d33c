// Open-loop gaits walked on the planar and the 3-D insect (evodyn analyze scripted): which feet
// are down when, the search keeps the farthest grid point and never a diverged one, the
// fallen-stance rule reaches the planar walk, the 3-D walk is the body's own record, and bad
// gaits and words are errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "evodyn/analysis/scripted_gait.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "support/experiments.hpp"
#include "support/scripted_tripod.hpp"

namespace evodyn {
namespace {

struct Insect {
  ModelPtr model = load_model("insect.xml");
  InsectLayout layout = InsectLayout::from_model(model.get(), "insect.xml");
};

TEST(ScriptedGait, ATripodHoldsL1R2L3DownForTheFirstDutyAndTheOthersHalfACycleLater) {
  const ScriptedGait tripod{.pattern = ScriptedPattern::Tripod, .period = 4.0, .duty = 0.6};
  for (const double time : {0.0, 2.3, 4.1}) {  // phases 0, 0.575, 0.025: the first tripod down
    EXPECT_TRUE(scripted_foot_down(tripod, 'L', 1, time)) << time;
    EXPECT_TRUE(scripted_foot_down(tripod, 'R', 2, time)) << time;
    EXPECT_TRUE(scripted_foot_down(tripod, 'L', 3, time)) << time;
  }
  EXPECT_FALSE(scripted_foot_down(tripod, 'R', 1, 1.0));  // phase 0.25 + 0.5
  EXPECT_TRUE(scripted_foot_down(tripod, 'R', 1, 2.3));   // 0.575 + 0.5 = 0.075
  EXPECT_FALSE(scripted_foot_down(tripod, 'L', 1, 2.5));  // 0.625: past the duty
  EXPECT_TRUE(scripted_foot_down(tripod, 'L', 2, 2.5));
  const ScriptedGait pronk{.pattern = ScriptedPattern::Pronk, .period = 4.0, .duty = 0.6};
  for (const char side : {'L', 'R'})
    for (int segment = 1; segment <= 3; ++segment) {
      EXPECT_TRUE(scripted_foot_down(pronk, side, segment, 2.3));
      EXPECT_FALSE(scripted_foot_down(pronk, side, segment, 2.5));
    }
}

TEST(ScriptedGait, ATripodOnTheShippedInsectWalksForwardAndFallsWhereItsTriangleEnds) {
  Insect insect;
  const ScriptedGait tripod{.pattern = ScriptedPattern::Tripod, .period = 5.5, .duty = 0.6};
  const ScriptedWalk walk = walk_scripted_gait(insect.model.get(), insect.layout, tripod, 220.0);
  EXPECT_GT(walk.distance, 100.0);
  EXPECT_NEAR(walk.speed, walk.distance / 220.0, 1e-12);
  // Hips 12.5 apart hold a lone tripod only while its feet are within 6.25 of their hips.
  EXPECT_GT(walk.falls, 0);
  EXPECT_GT(walk.stable_fraction, 0.5);
  EXPECT_LT(walk.stable_fraction, 1.0);
}

TEST(ScriptedGait, TheSearchKeepsTheFarthestGridPointAndCountsEveryOne) {
  Insect insect;
  const ScriptedGait base{.pattern = ScriptedPattern::Pronk};
  const std::vector<double> periods{4.0, 7.5}, duties{0.4, 0.65};
  const ScriptedSearch best = best_scripted_gait(
      [&](const ScriptedGait& g) { return walk_scripted_gait(insect.model.get(), insect.layout, g, 60.0); }, base,
      periods, duties);
  EXPECT_EQ(best.walks, 4);
  double farthest = -1e300;
  for (double period : periods)
    for (double duty : duties) {
      ScriptedGait gait = base;
      gait.period = period;
      gait.duty = duty;
      farthest = std::max(farthest, walk_scripted_gait(insect.model.get(), insect.layout, gait, 60.0).distance);
    }
  EXPECT_EQ(best.walk.distance, farthest);
  EXPECT_EQ(best.gait.pattern, ScriptedPattern::Pronk);
}

TEST(ScriptedGait, SlidingFeetChangeAWalkThatFallsAndAreReportedInItsJson) {
  Insect insect;
  ScriptedGait tripod{.pattern = ScriptedPattern::Tripod, .period = 5.5, .duty = 0.6};
  const ScriptedWalk held = walk_scripted_gait(insect.model.get(), insect.layout, tripod, 220.0);
  tripod.fallen_stance = FallenStance::Slide;
  const ScriptedWalk slid = walk_scripted_gait(insect.model.get(), insect.layout, tripod, 220.0);
  EXPECT_NE(held.distance, slid.distance);
  const nlohmann::json j = scripted_to_json(tripod, slid, 220.0);
  EXPECT_EQ(j.at("fallen_stance"), "slide");
  EXPECT_FALSE(j.contains("physical"));
}

TEST(ScriptedGait, TheSearchFindsTheSameGaitOnOneOrTwoThreads) {
  Insect insect;
  const ScriptedWalker walker = [&](const ScriptedGait& g) {
    return walk_scripted_gait(insect.model.get(), insect.layout, g, 40.0);
  };
  const std::vector<double> periods{3.0, 5.5, 8.0}, duties{0.5, 0.6, 0.7};
  const ScriptedSearch one = best_scripted_gait(walker, ScriptedGait{}, periods, duties, 1);
  const ScriptedSearch two = best_scripted_gait(walker, ScriptedGait{}, periods, duties, 2);
  EXPECT_EQ(one.walks, 9);
  EXPECT_EQ(two.walks, 9);
  EXPECT_EQ(one.gait.period, two.gait.period);
  EXPECT_EQ(one.gait.duty, two.gait.duty);
  EXPECT_EQ(one.walk.distance, two.walk.distance);  // bit for bit: each walk owns its body
}

TEST(ScriptedGait, TheSearchLeavesOutDivergedWalksAndCountsThem) {
  // A walker whose long periods "diverge" with a huge distance: the best must come from the others.
  const ScriptedWalker walker = [](const ScriptedGait& g) {
    ScriptedWalk walk;
    walk.diverged = g.period > 5.0;
    walk.distance = walk.diverged ? 1e9 : g.period * g.duty;
    return walk;
  };
  const std::vector<double> periods{2.0, 3.0, 9.0}, duties{0.5, 0.6};
  const ScriptedSearch best = best_scripted_gait(walker, ScriptedGait{}, periods, duties);
  EXPECT_EQ(best.walks, 6);
  EXPECT_EQ(best.diverged, 2);
  EXPECT_EQ(best.gait.period, 3.0);
  EXPECT_EQ(best.gait.duty, 0.6);
  EXPECT_FALSE(best.walk.diverged);
  // A first grid point that diverges is not kept as the best either.
  const std::vector<double> first_diverges{9.0, 2.0};
  EXPECT_EQ(best_scripted_gait(walker, ScriptedGait{}, first_diverges, duties).gait.period, 2.0);
}

std::shared_ptr<const Walker3dModel> insect3d() {
  return std::dynamic_pointer_cast<const Walker3dModel>(
      load_task_model(testing::defaults("walker3d"), testing::test_tasks()));
}

TEST(ScriptedGait, OnThe3dInsectTheWalkIsTheBodysOwnRecordUnderItsSettings) {
  const auto model = insect3d();
  const ScriptedGait tripod{.pattern = ScriptedPattern::Tripod, .period = 6.0, .duty = 0.5};
  const ScriptedWalk walk = walk_scripted_gait(*model, tripod, 60.0);
  // The same gait stepped by hand on a body made from the same settings walks the same.
  Insect3dBody body(model->body_model(), model->layout(), model->settings().control_step,
                    model->settings().min_double_stance);
  body.reset(std::vector<double>(body.leg_count(), 0.0), model->settings().settle);
  for (int k = 0; k < 600; ++k) testing::step_scripted_tripod(body, 6.0);
  ASSERT_TRUE(walk.physical.has_value());
  EXPECT_EQ(walk.distance, body.record().distance);
  EXPECT_GT(walk.distance, 30.0);
  EXPECT_NEAR(walk.speed, walk.distance / 60.0, 1e-12);
  EXPECT_EQ(walk.falls, 0);
  EXPECT_EQ(walk.stable_fraction, 1.0);
  EXPECT_GT(walk.physical->slip, 0.0);
  const nlohmann::json j = scripted_to_json(tripod, walk, 60.0);
  EXPECT_FALSE(j.contains("fallen_stance"));  // the 3-D insect has no such rule
  EXPECT_EQ(j.at("physical").at("falls"), 0);
  EXPECT_NEAR(j.at("physical").at("speed").get<double>(), walk.speed, 1e-12);
}

TEST(ScriptedGait, APronkOnThe3dInsectPutsItsBellyOnTheFloorAtEverySwing) {
  const auto model = insect3d();
  const ScriptedGait pronk{.pattern = ScriptedPattern::Pronk, .period = 6.0, .duty = 0.5};
  const ScriptedWalk walk = walk_scripted_gait(*model, pronk, 60.0);
  EXPECT_GE(walk.falls, 5);  // ten cycles, each lifting all six feet for 3 time units
  EXPECT_LT(walk.stable_fraction, 0.9);
  EXPECT_NEAR(walk.stable_fraction, 1.0 - walk.physical->fallen_time / 60.0, 1e-12);
}

TEST(ScriptedGait, ABadGaitOrRuleWordIsAnError) {
  Insect insect;
  const ScriptedGait no_period{.period = 0.0};
  EXPECT_THROW(walk_scripted_gait(insect.model.get(), insect.layout, no_period, 10.0), Error);
  const ScriptedGait full_duty{.duty = 1.0};
  EXPECT_THROW(walk_scripted_gait(insect.model.get(), insect.layout, full_duty, 10.0), Error);
  EXPECT_THROW(walk_scripted_gait(*insect3d(), no_period, 10.0), Error);
  EXPECT_THROW(scripted_foot_down(full_duty, 'L', 1, 0.0), Error);
  EXPECT_THROW(parse_scripted_pattern("gallop"), Error);
  EXPECT_EQ(parse_fallen_stance("slide"), FallenStance::Slide);
  EXPECT_EQ(parse_fallen_stance("hold"), FallenStance::Hold);
  EXPECT_THROW(parse_fallen_stance("slip"), Error);
}

}  // namespace
}  // namespace evodyn
