#pragma once
// Maps a batch of decoded genomes to errors. Each genome i of a batch draws its
// noise from its own stream, seeded by seeds[i], so the result is the same however
// the batch is split across workers (threads now, processes later).
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "evodyn/eval/task.hpp"

namespace evodyn {

struct BatchResult {
  std::vector<double> errors;
  std::size_t diverged = 0;  // genomes whose episode blew up (given the worst error)
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual BatchResult evaluate(std::span<const std::vector<double>> params,
                               std::span<const std::uint64_t> seeds) = 0;
  virtual int workers() const = 0;
};

// A worker process of an evaluation across processes (an MPI rank) stopped answering: it died or
// was killed. The batch's errors are lost; a run stops at its last checkpoint.
class WorkerLost : public Error {
 public:
  using Error::Error;
};

// Makes the evaluator of `model`, loaded from `config` (which workers in other processes load
// again), with `threads` per process. Empty: make_evaluator below, in this process alone.
using EvaluatorFactory =
    std::function<std::unique_ptr<Evaluator>(const Config& config, TaskModelPtr model, int threads)>;

// Every worker starts its own episode of the one shared model.
// threads <= 0: one per hardware core. threads == 1: evaluates on the calling thread.
std::unique_ptr<Evaluator> make_evaluator(TaskModelPtr model, int threads);
// `factory`'s evaluator, or make_evaluator's when it is empty.
std::unique_ptr<Evaluator> make_evaluator(const EvaluatorFactory& factory, const Config& config, TaskModelPtr model,
                                          int threads);

// Scores one genome on one episode, turning a divergence into the model's worst error. Throws
// StopRequested (base/stop_request.hpp) before it starts once a stop was requested: a batch then
// ends early, and its errors are not used.
double evaluate_guarded(const TaskModel& model, Episode& episode, std::span<const double> params, std::uint64_t seed,
                        bool& diverged);

}  // namespace evodyn
