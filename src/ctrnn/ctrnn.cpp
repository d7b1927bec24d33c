#include "evodyn/ctrnn.hpp"

#include <cmath>

#include "evodyn/error.hpp"

namespace evodyn {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

Ctrnn::Ctrnn(int size) { resize(size); }

void Ctrnn::resize(int size) {
  n_ = size;
  inv_tau_.assign(size, 1.0);
  theta_.assign(size, 0.0);
  weight_.assign(static_cast<std::size_t>(size) * size, 0.0);
  input_.assign(size, 0.0);
  y_.assign(size, 0.0);
  out_.assign(size, sigmoid(0.0));
}

void Ctrnn::set_time_constant(int i, double tau) {
  if (!(tau > 0.0)) throw Error("CTRNN time constant must be positive, got " + std::to_string(tau));
  inv_tau_[i] = 1.0 / tau;
}

void Ctrnn::set_state(int i, double y) {
  y_[i] = y;
  out_[i] = sigmoid(y - theta_[i]);
}

void Ctrnn::randomize_states(Rng& rng, double lo, double hi) {
  for (int i = 0; i < n_; ++i) set_state(i, rng.uniform(lo, hi));
}

void Ctrnn::step(double dt) {
  // Synchronous update: all derivatives use the outputs from before the step,
  // which live in out_ until the second loop rewrites them.
  const double* w = weight_.data();
  for (int i = 0; i < n_; ++i, w += n_) {
    double net = input_[i];
    for (int j = 0; j < n_; ++j) net += w[j] * out_[j];
    y_[i] += dt * inv_tau_[i] * (net - y_[i]);
  }
  for (int i = 0; i < n_; ++i) out_[i] = sigmoid(y_[i] - theta_[i]);
}

}  // namespace evodyn
