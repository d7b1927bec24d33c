#include "evodyn/task.hpp"

namespace evodyn {
namespace {

std::vector<TaskKind>& registry() {
  static std::vector<TaskKind> kinds;
  return kinds;
}

Interval interval_from(const Config& config, const std::string& key) {
  const auto& v = config.get_list(key);
  if (v.size() != 2 || !(v[0] < v[1]))
    throw Error(config.source() + ": " + key + ": must be [lo, hi] with lo < hi");
  return {v[0], v[1]};
}

}  // namespace

void Task::play(std::span<const double>, Rng&, int, StepObserver&) {
  throw Error("this task cannot play episodes");
}

TaskRegistrar::TaskRegistrar(TaskKind kind) { registry().push_back(std::move(kind)); }

const std::vector<TaskKind>& task_kinds() { return registry(); }

const TaskKind& find_task_kind(const std::string& name) {
  std::string known;
  for (const auto& kind : registry()) {
    if (kind.name == name) return kind;
    known += (known.empty() ? "" : ", ") + kind.name;
  }
  throw Error("unknown task '" + name + "' (known: " + known + ")");
}

std::unique_ptr<Task> make_task(const Config& config) {
  return find_task_kind(config.task_name()).make(config);
}

Encoding make_encoding(const Config& config, const Task& task) {
  KindRanges ranges;
  ranges.time_constant = interval_from(config, "encoding.time_constant_range");
  ranges.threshold = interval_from(config, "encoding.threshold_range");
  ranges.weight = interval_from(config, "encoding.weight_range");
  ranges.input_weight = interval_from(config, "encoding.input_weight_range");
  // The schema allows only "gaucsd" and "inclusive".
  const Grid grid = config.get_string("encoding.grid") == "inclusive" ? Grid::Inclusive : Grid::GAucsd;
  return Encoding(task.parameters(), static_cast<int>(config.get_int("encoding.bits_per_parameter")),
                  ranges, grid);
}

}  // namespace evodyn
