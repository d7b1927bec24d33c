#pragma once
// Maps a batch of decoded genomes to errors. Each genome i of a batch draws its
// noise from its own stream, seeded by seeds[i], so the result is the same however
// the batch is split across workers (threads now, processes later).
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "evodyn/task.hpp"

namespace evodyn {

struct BatchResult {
  std::vector<double> fitness;
  std::size_t diverged = 0;  // genomes whose simulation blew up (given the worst fitness)
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual BatchResult evaluate(std::span<const std::vector<double>> params,
                               std::span<const std::uint64_t> seeds) = 0;
  virtual int workers() const = 0;
};

using TaskFactory = std::function<std::unique_ptr<Task>()>;

// threads <= 0: one per hardware core. threads == 1: evaluates on the calling thread.
std::unique_ptr<Evaluator> make_evaluator(TaskFactory factory, int threads);

// Scores one genome on one task instance, turning a divergence into the worst fitness.
double evaluate_guarded(Task& task, std::span<const double> params, std::uint64_t seed, bool& diverged);

}  // namespace evodyn
