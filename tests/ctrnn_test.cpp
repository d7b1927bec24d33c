#include "evodyn/ctrnn/ctrnn.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

double euler_relaxation_error(double dt) {
  const double tau = 2.0, input = 1.5, y0 = -1.0;
  Ctrnn net(1);
  net.set_time_constant(0, tau);
  net.set_threshold(0, 0.7);
  net.set_input(0, input);
  net.set_state(0, y0);
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(10.0 / dt));
  for (int k = 1; k <= steps; ++k) {
    net.step(dt);
    const double exact = input + (y0 - input) * std::exp(-k * dt / tau);
    worst = std::max(worst, std::abs(net.state(0) - exact));
  }
  return worst;
}

TEST(Ctrnn, UncoupledNeuronFollowsTheEulerRecurrenceOfRelaxationToItsInput) {
  const double tau = 2.0, input = 1.5, dt = 0.1;
  Ctrnn net(1);
  net.set_time_constant(0, tau);
  net.set_threshold(0, 0.7);
  net.set_input(0, input);
  net.set_state(0, -1.0);
  double y = -1.0;
  for (int k = 0; k < 200; ++k) {
    net.step(dt);
    y += dt / tau * (input - y);
    ASSERT_NEAR(net.state(0), y, 1e-14) << "step " << k;
    EXPECT_DOUBLE_EQ(net.output(0), 1.0 / (1.0 + std::exp(0.7 - net.state(0))));
  }
  EXPECT_NEAR(net.state(0), input, 1e-4);  // relaxed to y* = I
}

TEST(Ctrnn, RelaxationMatchesTheExactSolutionToFirstOrderInTheStep) {
  const double coarse = euler_relaxation_error(0.1);
  const double fine = euler_relaxation_error(0.05);
  // Euler's global error for rate 1/tau is about |y0 - I| * dt / (2 e tau).
  EXPECT_LT(coarse, 2.5 * 0.1 / (2 * std::exp(1.0) * 2.0) * 1.05);
  EXPECT_GT(coarse, 0.0);
  EXPECT_NEAR(coarse / fine, 2.0, 0.1);
}

// Beer's (1995) two-neuron oscillator: w11 = w22 = 4.5, w12 = -1, w21 = 1, biases
// -2.75 and -1.75, i.e. thresholds 2.75 and 1.75 in Eq. 1's sigma(y - theta).
TEST(Ctrnn, BeersTwoNeuronOscillatorSettlesOnAStableLimitCycle) {
  Ctrnn net(2);
  net.set_weight(0, 0, 4.5);
  net.set_weight(1, 1, 4.5);
  net.set_weight(0, 1, -1.0);
  net.set_weight(1, 0, 1.0);
  net.set_threshold(0, 2.75);
  net.set_threshold(1, 1.75);
  net.set_state(0, 0.0);
  net.set_state(1, 0.0);
  const double dt = 0.01;
  std::vector<double> peak_times, peak_values;
  double before = net.state(0), now = before;
  for (int k = 1; k <= 40000; ++k) {
    net.step(dt);
    const double after = net.state(0);
    if (k > 10000 && now > before && now >= after) {
      peak_times.push_back(k * dt);
      peak_values.push_back(now);
    }
    before = now;
    now = after;
  }
  ASSERT_GE(peak_values.size(), 5u) << "no sustained oscillation";
  const double period = peak_times[1] - peak_times[0];
  EXPECT_GT(peak_values[0] - net.threshold(0), 0.5);  // swings well past the threshold
  for (std::size_t p = 1; p < peak_values.size(); ++p) {
    EXPECT_NEAR(peak_values[p], peak_values[0], 1e-3) << "peak " << p;
    EXPECT_NEAR(peak_times[p] - peak_times[p - 1], period, 2 * dt) << "period " << p;
  }
}

TEST(Ctrnn, OneStepOfAThreeNeuronNetworkMatchesEquationOne) {
  Rng rng(42);
  const int n = 3;
  Ctrnn net(n);
  double tau[n], theta[n], w[n][n], input[n], y[n];
  for (int i = 0; i < n; ++i) {
    tau[i] = rng.uniform(0.5, 5.0);
    theta[i] = rng.uniform(-4, 4);
    input[i] = rng.uniform(-2, 2);
    net.set_time_constant(i, tau[i]);
    net.set_threshold(i, theta[i]);
    net.set_input(i, input[i]);
    for (int j = 0; j < n; ++j) {
      w[j][i] = rng.uniform(-16, 16);
      net.set_weight(j, i, w[j][i]);
    }
  }
  for (int i = 0; i < n; ++i) {
    y[i] = rng.uniform(-3, 3);
    net.set_state(i, y[i]);
  }
  const double dt = 0.1;
  net.step(dt);
  for (int i = 0; i < n; ++i) {
    double sum = input[i];
    for (int j = 0; j < n; ++j) sum += w[j][i] / (1.0 + std::exp(theta[j] - y[j]));
    const double expected = y[i] + dt / tau[i] * (-y[i] + sum);
    EXPECT_NEAR(net.state(i), expected, 1e-12) << "neuron " << i;
    EXPECT_NEAR(net.output(i), 1.0 / (1.0 + std::exp(theta[i] - expected)), 1e-12);
  }
}

TEST(Ctrnn, NonPositiveTimeConstantsAreRejected) {
  Ctrnn net(2);
  EXPECT_THROW(net.set_time_constant(0, 0.0), Error);
  EXPECT_THROW(net.set_time_constant(1, -0.5), Error);
  EXPECT_THROW(net.set_time_constant(1, std::nan("")), Error);
  net.set_time_constant(0, 0.5);
  EXPECT_DOUBLE_EQ(net.time_constant(0), 0.5);
}

}  // namespace
}  // namespace evodyn
