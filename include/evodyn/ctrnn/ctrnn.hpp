#pragma once
// Continuous-time recurrent neural network, Eq. 1 of Beer & Gallagher (1992):
//   tau_i dy_i/dt = -y_i + sum_j w_ji sigma(y_j) + I_i(t),  sigma_j(x) = 1/(1 + exp(theta_j - x)),
// integrated with forward Euler and updated synchronously. Storage is sized once;
// step() allocates nothing.
#include <span>
#include <vector>

#include "evodyn/base/rng.hpp"

namespace evodyn {

double sigmoid(double x);

class Ctrnn {
 public:
  explicit Ctrnn(int size = 0);
  void resize(int size);
  int size() const { return n_; }

  void set_time_constant(int i, double tau);
  void set_threshold(int i, double theta) { theta_[i] = theta; }
  // Weight of the connection from neuron `from` to neuron `to` (w_{from,to} in Eq. 1).
  void set_weight(int from, int to, double w) { weight_[to * n_ + from] = w; }
  double time_constant(int i) const { return 1.0 / inv_tau_[i]; }
  double threshold(int i) const { return theta_[i]; }
  double weight(int from, int to) const { return weight_[to * n_ + from]; }

  void set_input(int i, double value) { input_[i] = value; }
  double input(int i) const { return input_[i]; }

  // Sets y_i and refreshes its output so the next step sees a consistent state.
  void set_state(int i, double y);
  void randomize_states(Rng& rng, double lo, double hi);
  double state(int i) const { return y_[i]; }
  double output(int i) const { return out_[i]; }
  std::span<const double> inputs() const { return input_; }
  std::span<const double> states() const { return y_; }
  std::span<const double> outputs() const { return out_; }

  void step(double dt);

 private:
  int n_ = 0;
  std::vector<double> inv_tau_, theta_, weight_, input_, y_, out_;
};

}  // namespace evodyn
