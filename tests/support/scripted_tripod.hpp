#pragma once
// An open-loop tripod on the 3-D insect, no controller: L1, R2, L3 and R1, L2, R3 swap every
// half period; the tripod down pushes back at full command, the other swings forward at full
// command (the tripod of `evodyn analyze scripted` at duty 0.5). Shared by the tests and the
// benchmarks, so both walk the same gait.
#include "evodyn/analysis/scripted_gait.hpp"
#include "evodyn/tasks/walker3d/body.hpp"

namespace evodyn::testing {

// One control step of the tripod at the body's clock.
inline void step_scripted_tripod(Insect3dBody& body, double period) {
  command_scripted_gait(body, ScriptedGait{.pattern = ScriptedPattern::Tripod, .period = period, .duty = 0.5});
  body.step();
}

}  // namespace evodyn::testing
