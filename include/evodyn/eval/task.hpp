#pragma once
// A task kind loads a TaskModel once from an experiment's config: everything that stays fixed
// while genomes are scored (the compiled body, the parameter specs, the starts, the settings),
// immutable and shared by every thread, as MuJoCo's mjModel. The model starts Episodes: the
// mutable part one worker owns (simulation state, network, scratch), as mjData. An episode turns
// decoded parameters into an error (lower is better) over the task's trials.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "evodyn/base/error.hpp"
#include "evodyn/base/rng.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/genome/encoding.hpp"

struct mjModel_;
struct mjData_;

namespace evodyn {

// Thrown by an episode whose dynamics blew up (NaN, bad accelerations): the evaluator gives the
// genome the model's worst error and counts it.
class EpisodeDiverged : public Error {
 public:
  using Error::Error;
};

// Sees every control step of a played episode (renderers, trace writers).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const mjModel_* model, const mjData_* data, double time) = 0;
};

class Episode {
 public:
  virtual ~Episode() = default;
  // Mean error over the task's trials; rng supplies every random draw.
  virtual double evaluate(std::span<const double> params, Rng& rng) = 0;
  // Runs trial `trial` of the evaluation, drawing from rng as evaluate() does, and shows each
  // step to `observer`.
  virtual void play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer);
};

class TaskModel {
 public:
  virtual ~TaskModel() = default;
  // Parameters in genome order, with their kinds (which set their ranges).
  virtual const std::vector<ParamSpec>& parameters() const = 0;
  // Error given to genomes whose episode diverged.
  virtual double worst_error() const = 0;
  // A digest of what the model read from files (its body, a fixed controller), or empty when it
  // reads none: a run refuses to resume when it changed.
  virtual std::string fingerprint() const { return {}; }
  // A fresh episode of this model; it must not outlive the model.
  virtual std::unique_ptr<Episode> start_episode() const = 0;
  // What the model's episodes did since the last call besides simulating, for a person watching
  // a run (a walker with body genes: bodies built and reused), or empty. Never part of a result.
  virtual std::string progress_note() const { return {}; }
};

using TaskModelPtr = std::shared_ptr<const TaskModel>;

struct TaskKind {
  std::string name;
  std::string summary;
  std::function<void(Schema&)> declare_keys;  // the task.* keys; empty when it has none
  // The parameters an experiment of this kind evolves, known without loading its model.
  std::function<std::vector<ParamSpec>(const Config&)> parameters;
  std::function<TaskModelPtr(const Config&)> load;
};

// The task kinds a program knows, listed explicitly (the shipped ones: tasks/task_list.hpp).
using TaskCatalog = std::span<const TaskKind>;
// Throws Error listing the known names.
const TaskKind& find_task_kind(TaskCatalog catalog, const std::string& name);

}  // namespace evodyn
