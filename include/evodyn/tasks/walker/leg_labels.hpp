#pragma once
// The legs of an insect body named by the convention of mjcf/insect.xml (and mjcf/insect3d.xml):
// bodies leg_<side><segment>, and the neighbours the controller couples. Shared by the planar and
// the 3-D insect, so both read one body description the same way.
#include <string>
#include <utility>
#include <vector>

#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn {

struct LegLabel {
  std::string label;  // "L1", "R3", ...
  char side = 'L';
  int segment = 1;    // counted from the front
};

// The bodies named leg_LABEL, left side front to back, then right side; `source` names the model
// in errors (a malformed label, two legs on one side and segment, no legs at all).
std::vector<LegLabel> find_leg_labels(const mjModel* model, const std::string& source);

// Pairs of leg indices: crossbody (same segment, both sides) and intersegmental (same side,
// adjacent segments), for legs ordered as find_leg_labels orders them.
struct LegNeighbours {
  std::vector<std::pair<int, int>> crossbody;
  std::vector<std::pair<int, int>> intersegmental;
};
LegNeighbours leg_neighbours(const std::vector<LegLabel>& legs);

}  // namespace evodyn
