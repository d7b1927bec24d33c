#pragma once
// De Jong's (1975) test functions F1-F5, the classic checks of a GA: built-in
// tasks "dejong_f1" ... "dejong_f5" that minimise a function instead of running
// a controller. Each variable is a ParamKind::Weight parameter, so the function's
// domain is set through encoding.weight_range (configs/dejong_f*.toml set it;
// the task refuses any other range, so a run always optimises the real function).
#include <span>

#include <vector>

#include "evodyn/base/rng.hpp"
#include "evodyn/eval/task.hpp"

namespace evodyn {

// The five task kinds dejong_f1 ... dejong_f5.
std::vector<TaskKind> dejong_task_kinds();

}  // namespace evodyn

namespace evodyn::dejong {

// F1 sphere, 3 variables in [-5.12, 5.12], minimum 0 at the origin.
double sphere(std::span<const double> x);
// F2 Rosenbrock's saddle, 2 variables in [-2.048, 2.048], minimum 0 at (1, 1).
double rosenbrock(std::span<const double> x);
// F3 step, 5 variables in [-5.12, 5.12]: 30 + sum floor(x_i), shifted by 30 from
// De Jong's sum so that the minimum (every x_i < -5) is 0 like the others.
double step(std::span<const double> x);
// F4 quartic with noise, 30 variables in [-1.28, 1.28]: sum i * x_i^4 + N(0, 1);
// the noiseless minimum is 0 at the origin.
double quartic_with_noise(std::span<const double> x, Rng& rng);
// F5 Shekel's foxholes, 2 variables in [-65.536, 65.536]:
// 1 / (1/500 + sum_j 1 / (j + sum_i (x_i - a_ij)^6)), minimum ~0.998004 at (-32, -32).
double shekel_foxholes(std::span<const double> x);

}  // namespace evodyn::dejong
