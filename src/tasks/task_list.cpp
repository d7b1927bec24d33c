#include "evodyn/tasks/task_list.hpp"

#include "evodyn/tasks/chemotaxis/task.hpp"
#include "evodyn/tasks/dejong.hpp"
#include "evodyn/tasks/walker/task.hpp"
#include "evodyn/tasks/walker3d/task.hpp"

namespace evodyn {

const std::vector<TaskKind>& shipped_task_kinds() {
  static const std::vector<TaskKind> kinds = [] {
    std::vector<TaskKind> all{chemotaxis_task_kind(), leg_task_kind(), walker_task_kind(), walker3d_task_kind()};
    for (auto& kind : dejong_task_kinds()) all.push_back(std::move(kind));
    return all;
  }();
  return kinds;
}

}  // namespace evodyn
