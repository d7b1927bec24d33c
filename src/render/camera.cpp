#include "evodyn/render/camera.hpp"

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

bool world_draws_an_arena(const mjModel* model) {
  for (int g = 0; g < model->ngeom; ++g)
    if (model->geom_bodyid[g] == 0 && model->geom_type[g] != mjGEOM_PLANE) return true;
  return false;
}

}  // namespace

int first_body_under_world(const mjModel* model) {
  for (int b = 1; b < model->nbody; ++b)
    if (model->body_parentid[b] == 0) return b;
  return -1;
}

int tracked_body(const mjModel* model, const CameraSettings& settings) {
  if (settings.track == "world") return -1;
  if (settings.track.empty()) return world_draws_an_arena(model) ? -1 : first_body_under_world(model);
  const int id = mj_name2id(model, mjOBJ_BODY, settings.track.c_str());
  if (id < 0) throw Error("--track " + settings.track + ": the model has no body of that name");
  return id;
}

SceneCamera::SceneCamera(const mjModel* model, const CameraSettings& settings)
    : body_(tracked_body(model, settings)) {
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = model->stat.center[i];
  const bool following = body_ >= 0;
  // MuJoCo's extent is about twice the model's radius: 1.5x frames a body with its
  // surroundings, 0.65x fits an arena seen from straight above (45 degree field of view).
  camera_.distance = settings.distance.value_or((following ? 1.5 : 0.65) * model->stat.extent);
  camera_.azimuth = settings.azimuth.value_or(90.0);
  camera_.elevation = settings.elevation.value_or(following ? -55.0 : -90.0);
}

mjvCamera& SceneCamera::aim(const mjData* data) {
  if (body_ >= 0)
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = data->subtree_com[3 * body_ + i];
  return camera_;
}

}  // namespace evodyn
