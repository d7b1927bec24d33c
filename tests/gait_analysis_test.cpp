#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "evodyn/analysis/gait.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/io/plot.hpp"
#include "evodyn/base/rng.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

// A made-up walk: every leg repeats `period` samples, swinging for the last
// (1 - duty) of them, its swing onset shifted by its phase; the body moves at `speed`.
struct SyntheticGait {
  std::map<std::string, double> phases;
  int period = 100;
  double duty = 0.7;
  double speed = 2.0;
  int samples = 2000;
  double dt = 0.1;

  GaitTrace trace() const {
    GaitTrace t;
    t.dt = dt;
    for (const auto& [label, phase] : phases) t.legs.push_back(label);
    const int stance = static_cast<int>(std::lround(duty * period));
    for (int i = 0; i < samples; ++i) {
      t.time.push_back(i * dt);
      t.body_x.push_back(speed * i * dt);
      t.body_velocity.push_back(speed);
      std::vector<std::uint8_t> down;
      for (const auto& [label, phase] : phases) {
        // Sample position within the cycle, counted from the swing onset.
        const int shift = static_cast<int>(std::lround(phase * period));
        const int in_cycle = ((i - shift) % period + period) % period;
        down.push_back(in_cycle >= period - stance ? 1 : 0);
      }
      t.foot_down.push_back(down);
      t.stable.push_back(1);
    }
    return t;
  }
};

const std::map<std::string, double> kTripod{{"L1", 0.0}, {"R2", 0.0}, {"L3", 0.0},
                                            {"R1", 0.5}, {"L2", 0.5}, {"R3", 0.5}};

const LegGait& leg(const GaitSummary& s, const std::string& label) {
  for (const auto& g : s.legs)
    if (g.label == label) return g;
  throw std::runtime_error("no leg " + label);
}

TEST(GaitAnalysis, PerfectTripodIsRecognisedWithTheConstructedNumbers) {
  SyntheticGait gait{kTripod};
  const GaitSummary s = analyze_gait(gait.trace(), {.transient = 20.0});
  ASSERT_TRUE(s.tripod.has_value());
  EXPECT_TRUE(*s.tripod);
  EXPECT_NEAR(s.speed, 2.0, 1e-9);
  EXPECT_NEAR(s.step_frequency, 0.1, 1e-9);  // period 100 samples of 0.1
  EXPECT_NEAR(s.duty_factor, 0.7, 1e-9);
  for (const auto& [label, phase] : kTripod) {
    const LegGait& g = leg(s, label);
    ASSERT_TRUE(g.phase.has_value()) << label;
    EXPECT_NEAR(*g.phase, phase, 1e-9) << label;
    EXPECT_NEAR(g.duty_factor, 0.7, 1e-9) << label;
    EXPECT_NEAR(*g.phase_spread, 0.0, 1e-6) << label;
    EXPECT_FALSE(std::signbit(*g.phase_spread)) << label;  // no "-0.000" in tables
  }
  EXPECT_DOUBLE_EQ(*s.stable_fraction, 1.0);
  EXPECT_EQ(*s.falls, 0);
  EXPECT_DOUBLE_EQ(s.start_time, 20.0);
}

TEST(GaitAnalysis, DutyFactorAndFrequencyFollowTheConstruction) {
  SyntheticGait gait{kTripod};
  gait.period = 40;
  gait.duty = 0.55;
  const GaitSummary s = analyze_gait(gait.trace());
  EXPECT_NEAR(s.step_frequency, 0.25, 1e-9);
  EXPECT_NEAR(s.duty_factor, 0.55, 1e-9);
  // 50 cycles, but the trace starts in swing: the first onset is not seen.
  EXPECT_EQ(leg(s, "L1").swing_onsets, 49);
}

TEST(GaitAnalysis, WaveGaitIsNotATripod) {
  // Metachronal wave from back to front on each side, sides half a cycle apart.
  SyntheticGait gait{{{"L3", 0.0}, {"L2", 1.0 / 3}, {"L1", 2.0 / 3}, {"R3", 0.5}, {"R2", 0.5 + 1.0 / 3}, {"R1", 1.0 / 6}}};
  gait.period = 90;
  gait.duty = 0.8;
  const GaitSummary s = analyze_gait(gait.trace());
  ASSERT_TRUE(s.tripod.has_value());
  EXPECT_FALSE(*s.tripod);
  // Phases are relative to L1: L2 lifts 1/3 cycle before L1, i.e. 2/3 after it.
  EXPECT_NEAR(*leg(s, "L1").phase, 0.0, 1e-9);
  EXPECT_NEAR(*leg(s, "L2").phase, 2.0 / 3, 1e-9);
  EXPECT_NEAR(*leg(s, "L3").phase, 1.0 / 3, 1e-9);
  EXPECT_NEAR(*leg(s, "R1").phase, 0.5, 1e-9);
}

TEST(GaitAnalysis, PhasesJitteringAroundZeroAverageToZeroNotOneHalf) {
  // R2 lifts alternately 3 samples after and before L1: phases 0.03 and 0.97.
  SyntheticGait gait{kTripod};
  GaitTrace t = gait.trace();
  const std::size_t r2 = std::find(t.legs.begin(), t.legs.end(), "R2") - t.legs.begin();
  const int swing = gait.period - static_cast<int>(std::lround(gait.duty * gait.period));
  for (auto& row : t.foot_down) row[r2] = 1;
  for (int cycle = 1; (cycle + 1) * gait.period < gait.samples; ++cycle) {
    const int onset = cycle * gait.period + (cycle % 2 == 0 ? 3 : -3);
    for (int i = onset; i < onset + swing; ++i) t.foot_down[i][r2] = 0;
  }
  const GaitSummary s = analyze_gait(t, {.transient = 20.0});
  const LegGait& g = leg(s, "R2");
  ASSERT_TRUE(g.phase.has_value());
  EXPECT_LT(std::min(*g.phase, 1.0 - *g.phase), 0.01);  // a linear mean would give 0.5
  EXPECT_NEAR(*g.phase_spread, 0.03, 0.002);  // circular std of +-0.03
  EXPECT_TRUE(*s.tripod);
}

TEST(GaitAnalysis, TripodToleranceIsApplied) {
  std::map<std::string, double> shifted = kTripod;
  shifted["R2"] = 0.16;  // the best-fitting tripod sits halfway: every leg within 0.08 of it
  SyntheticGait gait{shifted};
  EXPECT_TRUE(*analyze_gait(gait.trace(), {.tripod_tolerance = 0.1}).tripod);
  EXPECT_FALSE(*analyze_gait(gait.trace(), {.tripod_tolerance = 0.05}).tripod);
}

TEST(GaitAnalysis, TripodVerdictDoesNotDependOnWhereL1LiftsInTheTriple) {
  // Within each triple the legs lift in a rear-to-front wave spanning 0.12 cycles, with
  // L1 last (against L1 the rear legs are 0.12 off) or in the middle: both are the same
  // tripod, 0.06 from the best-fitting pattern.
  SyntheticGait l1_last{{{"L3", -0.12}, {"R2", -0.06}, {"L1", 0.0}, {"R3", 0.38}, {"L2", 0.44}, {"R1", 0.5}}};
  SyntheticGait l1_middle{{{"L3", -0.06}, {"R2", 0.0}, {"L1", 0.0}, {"R3", 0.44}, {"L2", 0.5}, {"R1", 0.56}}};
  for (const SyntheticGait& gait : {l1_last, l1_middle}) {
    const GaitSummary s = analyze_gait(gait.trace());
    ASSERT_TRUE(s.tripod_deviation.has_value());
    EXPECT_NEAR(*s.tripod_deviation, 0.06, 1e-9);
    EXPECT_TRUE(*s.tripod);
  }
  EXPECT_NEAR(*analyze_gait(SyntheticGait{kTripod}.trace()).tripod_deviation, 0.0, 1e-9);
  // The wave stretched to 0.24 cycles is 0.12 from any tripod.
  SyntheticGait stretched{{{"L3", -0.24}, {"R2", -0.12}, {"L1", 0.0}, {"R3", 0.26}, {"L2", 0.38}, {"R1", 0.5}}};
  EXPECT_NEAR(*analyze_gait(stretched.trace()).tripod_deviation, 0.12, 1e-9);
  EXPECT_FALSE(*analyze_gait(stretched.trace()).tripod);
}

TEST(GaitAnalysis, WaveGaitIsFarFromEveryTripod) {
  // Back-to-front waves, sides half a cycle apart. Offsets from the tripod targets:
  // L3 1/3, L2 1/6, L1 0, R3 0, R2 5/6, R1 2/3; the largest gap between them is 1/3, so
  // the shortest arc holding them spans 2/3 and the nearest tripod is 1/3 away.
  SyntheticGait gait{{{"L3", 1.0 / 3}, {"L2", 2.0 / 3}, {"L1", 0.0}, {"R3", 0.5}, {"R2", 5.0 / 6}, {"R1", 1.0 / 6}}};
  gait.period = 90;
  EXPECT_NEAR(*analyze_gait(gait.trace()).tripod_deviation, 1.0 / 3, 1e-9);
}

TEST(GaitAnalysis, PronkingIsInPhaseAndAQuarterCycleFromATripod) {
  // Every leg lifts at once, the middle pair 0.04 cycle late.
  SyntheticGait pronk{{{"L1", 0.0}, {"R1", 0.0}, {"L2", 0.04}, {"R2", 0.04}, {"L3", 0.0}, {"R3", 0.0}}};
  const GaitSummary s = analyze_gait(pronk.trace());
  EXPECT_NEAR(*s.in_phase_deviation, 0.02, 1e-9);
  EXPECT_FALSE(*s.tripod);
  // Offsets from the tripod targets: 0, 0.5, 0.54, 0.04, 0, 0.5 - two clusters half a cycle apart.
  EXPECT_NEAR(*s.tripod_deviation, 0.27, 1e-9);
  EXPECT_NEAR(*analyze_gait(SyntheticGait{kTripod}.trace()).in_phase_deviation, 0.25, 1e-9);
}

TEST(GaitAnalysis, NoSteppingGivesZeroFrequencyAndNoPhases) {
  SyntheticGait gait{kTripod};
  GaitTrace t = gait.trace();
  for (auto& row : t.foot_down) std::fill(row.begin(), row.end(), 1);
  for (auto& x : t.body_x) x = 0.0;
  const GaitSummary s = analyze_gait(t, {.transient = 10.0});
  EXPECT_EQ(s.step_frequency, 0.0);
  EXPECT_EQ(s.duty_factor, 1.0);
  EXPECT_EQ(s.speed, 0.0);
  for (const auto& g : s.legs) {
    EXPECT_EQ(g.swing_onsets, 0);
    EXPECT_FALSE(g.phase.has_value());
  }
  EXPECT_FALSE(*s.tripod);
  const nlohmann::json j = gait_to_json(s);
  EXPECT_TRUE(j["phases"]["L1"].is_null());
  EXPECT_TRUE(j["in_phase_deviation"].is_null());
  EXPECT_EQ(j["step_frequency"], 0.0);
}

TEST(GaitAnalysis, OtherLegCountsHavePhasesButNoTripodVerdict) {
  SyntheticGait gait{{{"L1", 0.0}, {"L2", 0.5}, {"R1", 0.5}, {"R2", 0.0}}};
  const GaitSummary s = analyze_gait(gait.trace());
  EXPECT_FALSE(s.tripod.has_value());
  EXPECT_NEAR(*leg(s, "R1").phase, 0.5, 1e-9);
  EXPECT_TRUE(gait_to_json(s)["tripod"].is_null());
  EXPECT_NEAR(*s.in_phase_deviation, 0.25, 1e-9);
}

TEST(GaitAnalysis, TransientIsSkipped) {
  // The first 30 time units are random foot flipping; the tripod follows.
  SyntheticGait gait{kTripod};
  GaitTrace t = gait.trace();
  Rng rng(7);
  for (std::size_t i = 0; i < 300; ++i)
    for (auto& foot : t.foot_down[i]) foot = rng.bit() ? 1 : 0;
  EXPECT_FALSE(*analyze_gait(t).tripod);
  EXPECT_TRUE(*analyze_gait(t, {.transient = 30.0}).tripod);
}

TEST(GaitAnalysis, StabilityFractionAndFallsAreCounted) {
  SyntheticGait gait{kTripod};
  GaitTrace t = gait.trace();
  for (std::size_t i = 100; i < 150; ++i) t.stable[i] = 0;  // one fall of 5 time units
  for (std::size_t i = 400; i < 450; ++i) t.stable[i] = 0;  // and another
  const GaitSummary s = analyze_gait(t);
  EXPECT_EQ(*s.falls, 2);
  EXPECT_NEAR(*s.stable_fraction, 1.0 - 100.0 / 2000.0, 1e-12);
  t.stable.clear();
  EXPECT_FALSE(analyze_gait(t).stable_fraction.has_value());
}

TEST(GaitAnalysis, JsonCarriesTheAgreedKeys) {
  SyntheticGait gait{kTripod};
  const nlohmann::json j = gait_to_json(analyze_gait(gait.trace()));
  for (const char* key : {"speed", "step_frequency", "duty_factor", "phases", "tripod", "tripod_tolerance",
                          "tripod_deviation", "in_phase_deviation"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["phases"].size(), 6u);
  EXPECT_NEAR(j["phases"]["L2"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(j["tripod"], true);
}

// The walks of an MPI job come back to rank 0 as JSON: reading it back must give the summary
// that was written, to the bit, or a tally over ranks would differ from one process's.
TEST(GaitAnalysis, JsonReadsBackToTheSameSummary) {
  SyntheticGait gait{kTripod};
  GaitTrace t = gait.trace();
  for (std::size_t i = 100; i < 150; ++i) t.stable[i] = 0;
  for (const GaitSummary& s : {analyze_gait(t), analyze_gait(SyntheticGait{{{"L1", 0.0}, {"R1", 0.3}}}.trace())}) {
    const nlohmann::json j = gait_to_json(s);
    const GaitSummary back = gait_from_json(nlohmann::json::parse(j.dump()), "test");
    EXPECT_EQ(gait_to_json(back), j);
    EXPECT_EQ(back.speed, s.speed);
    EXPECT_EQ(back.falls, s.falls);
    EXPECT_EQ(back.tripod_deviation, s.tripod_deviation);
    EXPECT_EQ(back.legs.size(), s.legs.size());
  }
  try {
    gait_from_json(nlohmann::json{{"speed", 1.0}}, "walk 3");
    FAIL() << "a partial summary was read";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("walk 3: not a gait summary", 0), 0u) << e.what();
  }
}

TEST(GaitAnalysis, InconsistentTracesAndOptionsAreErrors) {
  SyntheticGait gait{kTripod};
  GaitTrace t = gait.trace();
  t.body_x.pop_back();
  EXPECT_THROW(analyze_gait(t), Error);
  t = gait.trace();
  t.foot_down[5].pop_back();
  EXPECT_THROW(analyze_gait(t), Error);
  t = gait.trace();
  EXPECT_THROW(analyze_gait(t, {.transient = 1000.0}), Error);
  EXPECT_THROW(analyze_gait(t, {.tripod_tolerance = 0.0}), Error);
  EXPECT_THROW(analyze_gait(GaitTrace{}), Error);
}

TEST(GaitDiagram, WritesAPngWithOneBarPerSwing) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  SyntheticGait gait{kTripod};
  gait.samples = 600;
  const testing::ScratchFolder dir;
  const auto png = dir / "gait.png";
  save_gait_diagram(gait.trace(), png, "synthetic tripod");
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator{}), 1);
}

}  // namespace
}  // namespace evodyn
