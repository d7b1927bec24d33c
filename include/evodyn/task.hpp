#pragma once
// A task turns decoded controller parameters into an error (lower is better) over
// its trials. One instance is used by one thread at a time; a task owns its own
// simulation state (mjModel copy, mjData), so making one per worker is the way to
// share work across threads.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "evodyn/config.hpp"
#include "evodyn/encoding.hpp"
#include "evodyn/error.hpp"
#include "evodyn/rng.hpp"

struct mjModel_;
struct mjData_;

namespace evodyn {

// Thrown by a task when the simulation blows up (NaN, bad qacc); the evaluator
// gives that genome the task's worst fitness and counts it.
class SimulationDiverged : public Error {
 public:
  using Error::Error;
};

// Sees every control step of a played episode (renderers, trace writers).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const mjModel_* model, const mjData_* data, double time) = 0;
};

class Task {
 public:
  virtual ~Task() = default;
  // Parameters in genome order, with their kinds (which set their ranges).
  virtual const std::vector<ParamSpec>& parameters() const = 0;
  // Mean error over the task's trials; rng supplies every random draw.
  virtual double evaluate(std::span<const double> params, Rng& rng) = 0;
  // Error given to genomes whose simulation diverged.
  virtual double worst_fitness() const = 0;
  // A digest of what the task read from files (its body, a fixed controller), or empty when
  // it reads none: a run refuses to resume when it changed.
  virtual std::string fingerprint() const { return {}; }
  // Runs trial `trial` of the evaluation and shows each step to `observer`.
  virtual void play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer);
};

struct TaskKind {
  std::string name;
  std::string summary;
  std::function<void(Schema&)> declare_keys;
  std::function<std::unique_ptr<Task>(const Config&)> make;
};

// Self-registration: a task's source file holds `static TaskRegistrar r{TaskKind{...}};`.
struct TaskRegistrar {
  explicit TaskRegistrar(TaskKind kind);
};
const std::vector<TaskKind>& task_kinds();
const TaskKind& find_task_kind(const std::string& name);  // throws Error listing the known names

std::unique_ptr<Task> make_task(const Config& config);
// The encoding of a task's parameters with the config's bit count, ranges and grid.
Encoding make_encoding(const Config& config, const Task& task);

}  // namespace evodyn
