// Tallying many walks of one controller: the counts keep tripod, falls and both apart.
#include <gtest/gtest.h>

#include <vector>

#include "evodyn/analysis/gait_tally.hpp"
#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

GaitSummary walk(double speed, std::optional<bool> tripod, std::optional<int> falls) {
  GaitSummary s;
  s.speed = speed;
  s.tripod = tripod;
  s.falls = falls;
  return s;
}

TEST(GaitTally, CountsTripodsFallsAndStableTripodsSeparately) {
  const std::vector<GaitSummary> walks{walk(2.0, true, 0), walk(1.0, true, 3), walk(1.5, false, 0),
                                       walk(0.5, std::nullopt, std::nullopt)};
  const GaitTally t = tally_gaits(walks);
  EXPECT_EQ(t.walks, 4);
  EXPECT_EQ(t.tripods, 2);
  EXPECT_EQ(t.without_falls, 2);
  EXPECT_EQ(t.stable_tripods, 1);
  EXPECT_DOUBLE_EQ(t.speed_mean, 1.25);
  EXPECT_DOUBLE_EQ(t.speed_min, 0.5);
  EXPECT_DOUBLE_EQ(t.speed_max, 2.0);
  const auto j = tally_to_json(t);
  EXPECT_EQ(j["stable_tripod"], 1);
  EXPECT_DOUBLE_EQ(j["speed"]["mean"].get<double>(), 1.25);
}

TEST(GaitTally, TripodDeviationIsAveragedOverTheWalksThatDefineIt) {
  std::vector<GaitSummary> walks{walk(2.0, true, 0), walk(1.0, false, 0), walk(1.0, std::nullopt, 0)};
  walks[0].tripod_deviation = 0.02;
  walks[1].tripod_deviation = 0.12;
  const GaitTally t = tally_gaits(walks);
  EXPECT_EQ(t.with_tripod_deviation, 2);
  EXPECT_DOUBLE_EQ(t.tripod_deviation_mean, 0.07);
  EXPECT_DOUBLE_EQ(t.tripod_deviation_max, 0.12);
  EXPECT_DOUBLE_EQ(tally_to_json(t)["tripod_deviation"]["max"].get<double>(), 0.12);
  EXPECT_TRUE(tally_to_json(tally_gaits(std::vector<GaitSummary>{walk(1.0, std::nullopt, 0)}))["tripod_deviation"].is_null());
}

TEST(GaitTally, InPhaseCountsWalksWithinTheirOwnTolerance) {
  std::vector<GaitSummary> walks{walk(1.8, false, 16), walk(1.7, false, 15), walk(2.2, true, 0),
                                 walk(1.0, std::nullopt, std::nullopt)};
  walks[0].in_phase_deviation = 0.01;
  walks[1].in_phase_deviation = 0.08;
  walks[1].tripod_tolerance = 0.05;
  walks[2].in_phase_deviation = 0.25;
  const GaitTally t = tally_gaits(walks);
  EXPECT_EQ(t.in_phase, 1);
  EXPECT_EQ(tally_to_json(t)["in_phase"], 1);
}

TEST(GaitTally, NoWalksIsAnError) { EXPECT_THROW(tally_gaits({}), Error); }

}  // namespace
}  // namespace evodyn
