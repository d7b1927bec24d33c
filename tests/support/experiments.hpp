#pragma once
// Experiments as the tests know them: the shipped task kinds plus the test-only noisy sphere,
// and one way to load, default and play a task of that catalog.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "evodyn/experiment/experiment.hpp"
#include "evodyn/tasks/task_list.hpp"
#include "support/noisy_sphere_task.hpp"

namespace evodyn::testing {

inline TaskCatalog test_tasks() {
  static const std::vector<TaskKind> kinds = [] {
    std::vector<TaskKind> all = shipped_task_kinds();
    all.push_back(noisy_sphere_kind());
    return all;
  }();
  return kinds;
}

inline Config defaults(const std::string& task_name) { return experiment_defaults(task_name, test_tasks()); }
inline Config load_config(const std::string& path) { return load_experiment(path, test_tasks()); }
inline Config config_from_toml(const std::string& text, const std::string& source) {
  return experiment_from_toml(text, source, test_tasks());
}
inline Config config_from_json(const nlohmann::json& j, const std::string& source) {
  return experiment_from_json(j, source, test_tasks());
}

// A model with one episode of it: what a test that scores or plays genomes by hand needs.
class TestTask {
 public:
  explicit TestTask(TaskModelPtr model) : model_(std::move(model)), episode_(model_->start_episode()) {}
  const TaskModel& model() const { return *model_; }
  const TaskModelPtr& shared_model() const { return model_; }
  Episode& episode() { return *episode_; }
  const std::vector<ParamSpec>& parameters() const { return model_->parameters(); }
  double worst_error() const { return model_->worst_error(); }
  std::string fingerprint() const { return model_->fingerprint(); }
  double evaluate(std::span<const double> params, Rng& rng) { return episode_->evaluate(params, rng); }
  void play(std::span<const double> params, Rng& rng, int trial, StepObserver& observer) {
    episode_->play(params, rng, trial, observer);
  }

 private:
  TaskModelPtr model_;
  std::unique_ptr<Episode> episode_;
};

inline std::unique_ptr<TestTask> make_task(const Config& config) {
  return std::make_unique<TestTask>(load_task_model(config, test_tasks()));
}

inline GenomeRecord read_genome(const std::filesystem::path& path) { return evodyn::read_genome(path, test_tasks()); }

}  // namespace evodyn::testing
