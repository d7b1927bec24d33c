// Open-loop gaits walked on the insect (evodyn analyze scripted): the search keeps the farthest
// grid point, the fallen-stance rule reaches the walk, and bad gaits and words are errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "evodyn/analysis/scripted_gait.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn {
namespace {

struct Insect {
  ModelPtr model = load_model("insect.xml");
  InsectLayout layout = InsectLayout::from_model(model.get(), "insect.xml");
};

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
  const ScriptedSearch best = best_scripted_gait(insect.model.get(), insect.layout, base, 60.0, periods, duties);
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
  EXPECT_EQ(scripted_to_json(tripod, slid).at("fallen_stance"), "slide");
}

TEST(ScriptedGait, ABadGaitOrRuleWordIsAnError) {
  Insect insect;
  const ScriptedGait no_period{.period = 0.0};
  EXPECT_THROW(walk_scripted_gait(insect.model.get(), insect.layout, no_period, 10.0), Error);
  const ScriptedGait full_duty{.duty = 1.0};
  EXPECT_THROW(walk_scripted_gait(insect.model.get(), insect.layout, full_duty, 10.0), Error);
  EXPECT_THROW(parse_scripted_pattern("gallop"), Error);
  EXPECT_EQ(parse_fallen_stance("slide"), FallenStance::Slide);
  EXPECT_EQ(parse_fallen_stance("hold"), FallenStance::Hold);
  EXPECT_THROW(parse_fallen_stance("slip"), Error);
}

}  // namespace
}  // namespace evodyn
