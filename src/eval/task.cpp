#include "evodyn/eval/task.hpp"

namespace evodyn {

void Episode::play(std::span<const double>, Rng&, int, StepObserver&) {
  throw Error("this task cannot play episodes");
}

const TaskKind& find_task_kind(TaskCatalog catalog, const std::string& name) {
  std::string known;
  for (const auto& kind : catalog) {
    if (kind.name == name) return kind;
    known += (known.empty() ? "" : ", ") + kind.name;
  }
  throw Error("unknown task '" + name + "' (known: " + known + ")");
}

}  // namespace evodyn
