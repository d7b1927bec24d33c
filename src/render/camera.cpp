#include "evodyn/render/camera.hpp"

#include "evodyn/error.hpp"

namespace evodyn {

int tracked_body(const mjModel* model, const CameraSettings& settings) {
  if (settings.track == "world") return -1;
  if (settings.track.empty()) {
    for (int b = 1; b < model->nbody; ++b)
      if (model->body_parentid[b] == 0) return b;
    return -1;
  }
  const int id = mj_name2id(model, mjOBJ_BODY, settings.track.c_str());
  if (id < 0) throw Error("--track " + settings.track + ": the model has no body of that name");
  return id;
}

SceneCamera::SceneCamera(const mjModel* model, const CameraSettings& settings)
    : body_(tracked_body(model, settings)) {
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = model->stat.center[i];
  // The extent spans the whole model (arena walls included), so 1.5x frames it
  // with a margin at the default elevation.
  camera_.distance = settings.distance > 0.0 ? settings.distance : 1.5 * model->stat.extent;
  camera_.azimuth = settings.azimuth;
  camera_.elevation = settings.elevation;
}

mjvCamera& SceneCamera::aim(const mjData* data) {
  if (body_ >= 0)
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = data->subtree_com[3 * body_ + i];
  return camera_;
}

}  // namespace evodyn
