#pragma once
// The task kinds evodyn ships, listed explicitly (as mujoco_mpc's task list): a program offers
// the kinds it passes on, and links the tasks it names.
#include <vector>

#include "evodyn/eval/task.hpp"

namespace evodyn {

// chemotaxis, leg, walker, dejong_f1 ... dejong_f5, in that order.
const std::vector<TaskKind>& shipped_task_kinds();

}  // namespace evodyn
