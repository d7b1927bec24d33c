#pragma once
// Where the renderer looks from. A body on an open floor (the walker's torso) is
// followed: the look-at point is the subtree centre of mass of the first body
// under the world. A model whose world body draws more than a floor (the
// chemotaxis arena: walls and patch) is filmed whole from above by a fixed camera,
// so the path to the patch stays in one frame. --track overrides either choice.
#include <mujoco/mujoco.h>

#include <optional>
#include <string>

namespace evodyn {

struct CameraSettings {
  std::string track;                 // body name, "world" (fixed camera), or "" (the choice above)
  std::optional<double> distance;    // default: 1.5 x the model's extent when following, 0.65 x when fixed
  std::optional<double> azimuth;     // degrees about +z; default 90: looking along +y, +x runs to the right
  std::optional<double> elevation;   // degrees, negative looks down; default -55 following, -90 fixed
};

// The first body whose parent is the world (the agent, the torso), or -1.
int first_body_under_world(const mjModel* model);
// The body the settings follow, or -1 for a fixed camera; throws Error for an unknown name.
int tracked_body(const mjModel* model, const CameraSettings& settings);

class SceneCamera {
 public:
  SceneCamera(const mjModel* model, const CameraSettings& settings);
  // The camera for this state: a free camera whose look-at point is the tracked
  // body's subtree centre of mass (give it a state whose positions are current:
  // see copy_with_positions). MuJoCo's
  // own tracking camera is not used because it eases towards the body, so the
  // image would depend on the history of frames rather than on the state.
  mjvCamera& aim(const mjData* data);
  int body() const { return body_; }

 private:
  mjvCamera camera_;
  int body_;
};

}  // namespace evodyn
