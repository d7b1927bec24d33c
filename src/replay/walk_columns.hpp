#pragma once
// What the replays of the planar and the 3-D walkers share: each leg's angle and foot columns,
// and the random stream of a replay's walk k.
#include <cstdint>

#include "evodyn/base/rng.hpp"
#include "evodyn/replay/trace_table.hpp"
#include "evodyn/tasks/walker/trace.hpp"

namespace evodyn {

// angle_<leg> for every leg, then foot_down_<leg>.
inline void add_leg_columns(TraceTable& table, const GaitTrace& gait) {
  for (std::size_t leg = 0; leg < gait.legs.size(); ++leg) table.add("angle_" + gait.legs[leg], column_of(gait.leg_angle, leg));
  for (std::size_t leg = 0; leg < gait.legs.size(); ++leg) table.add("foot_down_" + gait.legs[leg], column_of(gait.foot_down, leg));
}

// Walk k of a replay: its start and neuron states do not depend on how many walks are played.
inline Rng walk_rng(std::uint64_t seed, std::size_t k) { return Rng(stream_seed(seed, 0, k)); }

}  // namespace evodyn
