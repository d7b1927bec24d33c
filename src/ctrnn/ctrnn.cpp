#include "evodyn/ctrnn/ctrnn.hpp"

#include <cmath>

#include "evodyn/base/error.hpp"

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
  // which live in out_ until the second loop rewrites them. Four rows are summed
  // side by side so their additions overlap in the pipeline; each row still adds
  // its terms in order j = 0..n-1, so the result is that of the plain loop.
  const int n = n_;
  const double* out = out_.data();
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const double* w0 = weight_.data() + static_cast<std::size_t>(i) * n;
    const double* w1 = w0 + n;
    const double* w2 = w1 + n;
    const double* w3 = w2 + n;
    double net0 = input_[i], net1 = input_[i + 1], net2 = input_[i + 2], net3 = input_[i + 3];
    for (int j = 0; j < n; ++j) {
      const double o = out[j];
      net0 += w0[j] * o;
      net1 += w1[j] * o;
      net2 += w2[j] * o;
      net3 += w3[j] * o;
    }
    y_[i] += dt * inv_tau_[i] * (net0 - y_[i]);
    y_[i + 1] += dt * inv_tau_[i + 1] * (net1 - y_[i + 1]);
    y_[i + 2] += dt * inv_tau_[i + 2] * (net2 - y_[i + 2]);
    y_[i + 3] += dt * inv_tau_[i + 3] * (net3 - y_[i + 3]);
  }
  for (; i < n; ++i) {
    const double* w = weight_.data() + static_cast<std::size_t>(i) * n;
    double net = input_[i];
    for (int j = 0; j < n; ++j) net += w[j] * out[j];
    y_[i] += dt * inv_tau_[i] * (net - y_[i]);
  }
  for (int k = 0; k < n; ++k) out_[k] = sigmoid(y_[k] - theta_[k]);
}

}  // namespace evodyn
