// De Jong's test functions and their tasks and configs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "evodyn/base/error.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/tasks/dejong.hpp"
#include "support/experiments.hpp"

namespace evodyn {
namespace {

TEST(DeJong, FunctionsTakeTheirKnownValues) {
  EXPECT_EQ(dejong::sphere(std::vector<double>{0, 0, 0}), 0.0);
  EXPECT_DOUBLE_EQ(dejong::sphere(std::vector<double>{1, -2, 3}), 14.0);
  EXPECT_EQ(dejong::rosenbrock(std::vector<double>{1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(dejong::rosenbrock(std::vector<double>{0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(dejong::rosenbrock(std::vector<double>{-2.048, -2.048}), 100 * std::pow(2.048 * 2.048 + 2.048, 2) + 3.048 * 3.048);
  EXPECT_EQ(dejong::step(std::vector<double>(5, -5.12)), 0.0);
  EXPECT_EQ(dejong::step(std::vector<double>(5, -5.0)), 5.0);
  EXPECT_EQ(dejong::step(std::vector<double>(5, 0.5)), 30.0);
  EXPECT_EQ(dejong::step(std::vector<double>(5, 5.12)), 55.0);
  EXPECT_NEAR(dejong::shekel_foxholes(std::vector<double>{-32, -32}), 0.998004, 1e-6);
  EXPECT_NEAR(dejong::shekel_foxholes(std::vector<double>{32, 32}), 1.0 / (0.002 + 1.0 / 25.0), 1e-3);
}

TEST(DeJong, QuarticNoiseIsStandardNormalFromTheGivenStream) {
  const std::vector<double> origin(30, 0.0), ones(30, 1.0);
  Rng rng(3);
  double sum = 0.0, squares = 0.0;
  const int draws = 20000;
  for (int k = 0; k < draws; ++k) {
    const double f = dejong::quartic_with_noise(origin, rng);
    sum += f;
    squares += f * f;
  }
  EXPECT_NEAR(sum / draws, 0.0, 0.03);
  EXPECT_NEAR(squares / draws, 1.0, 0.04);
  Rng a(5), b(5);
  EXPECT_EQ(dejong::quartic_with_noise(ones, a), dejong::quartic_with_noise(ones, b));
  Rng c(5);
  EXPECT_NEAR(dejong::quartic_with_noise(ones, c), 465.0, 6.0);  // sum of i, i = 1..30
}

struct Case {
  const char* name;
  std::size_t variables, bits;
  double bound;
};

class DeJongConfig : public ::testing::TestWithParam<Case> {};

TEST_P(DeJongConfig, LoadsWithTheStandardDomainAndBitCount) {
  const Case c = GetParam();
  const Config config = evodyn::testing::load_config(std::string(EVODYN_SOURCE_DIR "/configs/") + c.name + ".toml");
  const auto task = evodyn::testing::make_task(config);
  const Encoding encoding = make_encoding(config, task->parameters());
  EXPECT_EQ(encoding.param_count(), c.variables);
  EXPECT_EQ(encoding.bit_count(), c.bits);
  for (const Interval& i : encoding.intervals()) {
    EXPECT_EQ(i.lo, -c.bound);
    EXPECT_EQ(i.hi, c.bound);
  }
  // The worst error bounds the function on its domain.
  Rng rng(1);
  const std::vector<double> corner(c.variables, c.bound);
  EXPECT_GE(task->worst_error(), task->evaluate(corner, rng) - 10.0);
}

TEST_P(DeJongConfig, RefusesAnotherDomain) {
  Config config = evodyn::testing::load_config(std::string(EVODYN_SOURCE_DIR "/configs/") + GetParam().name + ".toml");
  config.set_from_string("encoding.weight_range=[-16.0, 16.0]");
  try {
    evodyn::testing::make_task(config);
    FAIL() << "accepted the wrong domain";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("encoding.weight_range"), std::string::npos) << e.what();
  }
}

// De Jong's bit counts: 10, 12, 10, 8 and 17 bits per variable.
INSTANTIATE_TEST_SUITE_P(Functions, DeJongConfig,
                         ::testing::Values(Case{"dejong_f1", 3, 30, 5.12}, Case{"dejong_f2", 2, 24, 2.048},
                                         Case{"dejong_f3", 5, 50, 5.12}, Case{"dejong_f4", 30, 240, 1.28},
                                         Case{"dejong_f5", 2, 34, 65.536}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace evodyn
