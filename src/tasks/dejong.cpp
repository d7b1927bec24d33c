#include "evodyn/tasks/dejong.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "evodyn/eval/task.hpp"

namespace evodyn {
namespace dejong {

double sphere(std::span<const double> x) {
  double sum = 0.0;
  for (double xi : x) sum += xi * xi;
  return sum;
}

double rosenbrock(std::span<const double> x) {
  const double a = x[0] * x[0] - x[1];
  const double b = 1.0 - x[0];
  return 100.0 * a * a + b * b;
}

double step(std::span<const double> x) {
  double sum = 6.0 * static_cast<double>(x.size());
  for (double xi : x) sum += std::floor(xi);
  return sum;
}

double quartic_with_noise(std::span<const double> x, Rng& rng) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double square = x[i] * x[i];
    sum += static_cast<double>(i + 1) * square * square;
  }
  return sum + rng.normal();
}

double shekel_foxholes(std::span<const double> x) {
  static constexpr std::array<double, 5> grid{-32.0, -16.0, 0.0, 16.0, 32.0};
  double sum = 0.0;
  for (int j = 0; j < 25; ++j) {
    const double dx = x[0] - grid[j % 5];
    const double dy = x[1] - grid[j / 5];
    sum += 1.0 / (j + 1 + std::pow(dx, 6) + std::pow(dy, 6));
  }
  return 1.0 / (1.0 / 500.0 + sum);
}

}  // namespace dejong

namespace {

struct Function {
  const char* task_name;
  const char* summary;
  std::size_t variables;
  double bound;  // domain [-bound, bound] per variable
  std::function<double(std::span<const double>, Rng&)> f;
  double worst;  // the function's largest value on its domain (F4: without noise)
};

class DeJongEpisode final : public Episode {
 public:
  explicit DeJongEpisode(const Function& function) : function_(function) {}
  double evaluate(std::span<const double> params, Rng& rng) override { return function_.f(params, rng); }

 private:
  const Function& function_;
};

std::vector<ParamSpec> variables_of(const Function& function) {
  std::vector<ParamSpec> params;
  for (std::size_t i = 0; i < function.variables; ++i)
    params.push_back({std::string("x").append(std::to_string(i + 1)), ParamKind::Weight});
  return params;
}

class DeJongModel final : public TaskModel {
 public:
  DeJongModel(const Function& function, const Config& config) : function_(function), params_(variables_of(function)) {
    const auto& range = config.get_list("encoding.weight_range");
    if (range.size() != 2 || range[0] != -function.bound || range[1] != function.bound) {
      const std::string bound = format(function.bound);
      std::string message = config.source();
      message.append(": encoding.weight_range: ").append(function.task_name);
      message.append(" is defined on [-").append(bound).append(", ").append(bound);
      message.append("]; set encoding.weight_range to that domain");
      throw Error(message);
    }
  }
  const std::vector<ParamSpec>& parameters() const override { return params_; }
  double worst_error() const override { return function_.worst; }
  std::unique_ptr<Episode> start_episode() const override { return std::make_unique<DeJongEpisode>(function_); }

 private:
  static std::string format(double v) {
    std::string s = std::to_string(v);
    while (s.back() == '0') s.pop_back();
    return s;
  }
  const Function& function_;
  std::vector<ParamSpec> params_;
};

template <double (*F)(std::span<const double>)>
double noiseless(std::span<const double> x, Rng&) { return F(x); }

double corner_value(double (*f)(std::span<const double>), std::size_t n, double corner) {
  const std::vector<double> x(n, corner);
  return f(x);
}

const std::array<Function, 5>& functions() {
  static const std::array<Function, 5> all{{
      {"dejong_f1", "De Jong F1: sphere, 3 variables", 3, 5.12, noiseless<dejong::sphere>,
       corner_value(dejong::sphere, 3, 5.12)},
      {"dejong_f2", "De Jong F2: Rosenbrock's saddle, 2 variables", 2, 2.048, noiseless<dejong::rosenbrock>,
       corner_value(dejong::rosenbrock, 2, -2.048)},
      {"dejong_f3", "De Jong F3: step function (30 + sum floor), 5 variables", 5, 5.12,
       noiseless<dejong::step>, corner_value(dejong::step, 5, 5.12)},
      {"dejong_f4", "De Jong F4: quartic with Gaussian noise, 30 variables", 30, 1.28,
       dejong::quartic_with_noise, 465.0 * std::pow(1.28, 4)},
      {"dejong_f5", "De Jong F5: Shekel's foxholes, 2 variables", 2, 65.536, noiseless<dejong::shekel_foxholes>,
       500.0},
  }};
  return all;
}

}  // namespace

std::vector<TaskKind> dejong_task_kinds() {
  std::vector<TaskKind> kinds;
  for (const Function& function : functions())
    kinds.push_back(TaskKind{function.task_name, function.summary, nullptr,
                             [&function](const Config&) { return variables_of(function); },
                             [&function](const Config& config) -> TaskModelPtr {
                               return std::make_shared<DeJongModel>(function, config);
                             }});
  return kinds;
}

}  // namespace evodyn
