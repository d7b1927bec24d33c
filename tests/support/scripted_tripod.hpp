#pragma once
// An open-loop tripod on the 3-D insect, no controller: L1, R2, L3 and R1, L2, R3 swap every
// half period; the tripod down pushes back at full command, the other swings forward at full
// command. Shared by the tests and the benchmarks, so both walk the same gait.
#include <cmath>

#include "evodyn/tasks/walker3d/body.hpp"

namespace evodyn::testing {

inline bool in_first_tripod(const LegLabel& leg) { return (leg.side == 'L') == (leg.segment % 2 == 1); }

// One control step of the tripod at the body's clock.
inline void step_scripted_tripod(Insect3dBody& body, double period) {
  const bool first_down = std::fmod(body.time(), period) < 0.5 * period;
  for (int leg = 0; leg < body.leg_count(); ++leg) {
    const bool down = in_first_tripod(body.layout().legs[leg].name) == first_down;
    body.set_foot(leg, down);
    body.set_command(leg, down ? -1.0 : 1.0);
  }
  body.step();
}

}  // namespace evodyn::testing
