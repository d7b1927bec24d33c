#pragma once
// Where the renderer looks from. By default the camera follows the subtree centre
// of mass of the first body under the world (the agent or the torso), so a body
// that walks or drives away stays in view; "world" keeps a fixed camera on the
// model's centre instead (all of an arena in one view, or a test's fixed frame).
#include <mujoco/mujoco.h>

#include <string>

namespace evodyn {

struct CameraSettings {
  std::string track;        // body name, "world" for a fixed camera, "" for the first body under the world
  double distance = 0.0;    // 0: a multiple of the model's extent (see SceneCamera)
  double azimuth = 90.0;    // degrees about +z; 90 looks along +y, so +x runs to the right
  double elevation = -30.0; // degrees; negative looks down
};

// The body the settings follow, or -1 for a fixed camera; throws Error for an unknown name.
int tracked_body(const mjModel* model, const CameraSettings& settings);

class SceneCamera {
 public:
  SceneCamera(const mjModel* model, const CameraSettings& settings);
  // The camera for this state: a free camera whose look-at point is the tracked
  // body's subtree centre of mass (mj_step and mj_forward compute it). MuJoCo's
  // own tracking camera is not used because it eases towards the body, so the
  // image would depend on the history of frames rather than on the state.
  mjvCamera& aim(const mjData* data);
  int body() const { return body_; }

 private:
  mjvCamera camera_;
  int body_;
};

}  // namespace evodyn
