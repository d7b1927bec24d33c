#include "evodyn/render/scene_decor.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

namespace evodyn {
namespace {

mjvGeom* next_geom(mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  return scene->geoms + scene->ngeom++;
}

void tag_as_decor(mjvGeom* g) {
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
}

}  // namespace

double grid_spacing(double half_x, double half_y) {
  const double target = std::min(half_x, half_y) / 3.0;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double step : {5.0, 2.0, 1.0})
    if (step * decade <= target) return step * decade;
  return decade;
}

void add_floor_grid(const mjModel* model, const mjData* data, mjvScene* scene) {
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_bodyid[g] != 0 || model->geom_type[g] != mjGEOM_PLANE) continue;
    const double half_x = model->geom_size[3 * g], half_y = model->geom_size[3 * g + 1];
    if (half_x <= 0 || half_y <= 0) continue;  // an infinite plane has no edge to stop the lines at
    const double spacing = grid_spacing(half_x, half_y);
    const double line = 0.015 * spacing;
    const mjtNum* origin = data->geom_xpos + 3 * g;
    const mjtNum* frame = data->geom_xmat + 9 * g;  // columns: the plane's x, y and normal axes
    float rgba[4];
    for (int c = 0; c < 3; ++c) rgba[c] = 0.7f * model->geom_rgba[4 * g + c];
    rgba[3] = 1.0f;
    // axis 0: lines along the plane's x at steps in y; axis 1 the other way.
    for (int axis = 0; axis < 2; ++axis) {
      const double along = axis == 0 ? half_x : half_y;
      const double across = axis == 0 ? half_y : half_x;
      for (double offset = -std::floor(across / spacing) * spacing; offset <= across + 1e-9; offset += spacing) {
        mjvGeom* geom = next_geom(scene);
        if (!geom) return;
        const double local[3] = {axis == 0 ? 0.0 : offset, axis == 0 ? offset : 0.0, 0.02 * line};
        mjtNum pos[3], size[3] = {axis == 0 ? along : line, axis == 0 ? line : along, 0.01 * line};
        for (int r = 0; r < 3; ++r)
          pos[r] = origin[r] + frame[3 * r] * local[0] + frame[3 * r + 1] * local[1] + frame[3 * r + 2] * local[2];
        mjv_initGeom(geom, mjGEOM_BOX, size, pos, frame, rgba);
        tag_as_decor(geom);
      }
    }
  }
}

void add_path(std::span<const WorldPoint> points, double width, mjvScene* scene) {
  const float rgba[4] = {0.85f, 0.35f, 0.1f, 1.0f};
  for (std::size_t i = 1; i < points.size(); ++i) {
    const WorldPoint& a = points[i - 1];
    const WorldPoint& b = points[i];
    if (a == b) continue;  // a zero-length connector has no direction
    mjvGeom* geom = next_geom(scene);
    if (!geom) return;
    mjv_initGeom(geom, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(geom, mjGEOM_CAPSULE, width, a[0], a[1], a[2], b[0], b[1], b[2]);
    tag_as_decor(geom);
    geom->emission = 0.3f;
  }
}

PlantedFeet::PlantedFeet(const mjModel* model) {
  for (int pin = 0; pin < model->neq; ++pin) {
    const char* name = mj_id2name(model, mjOBJ_EQUALITY, pin);
    if (!name || std::string_view(name).substr(0, 4) != "pin_") continue;
    const int geom = mj_name2id(model, mjOBJ_GEOM, ("foot_" + std::string(name + 4)).c_str());
    if (geom >= 0) feet_.push_back({pin, geom});
  }
}

void PlantedFeet::colour(const mjModel* shown, mjvScene* scene) const {
  constexpr float kDown[4] = {0.12f, 0.12f, 0.12f, 1.0f};
  for (const Foot& foot : feet_) {
    if (!shown->eq_active[foot.pin]) continue;
    for (int g = 0; g < scene->ngeom; ++g) {
      mjvGeom& geom = scene->geoms[g];
      if (geom.objtype == mjOBJ_GEOM && geom.objid == foot.geom) std::copy_n(kDown, 4, geom.rgba);
    }
  }
}

}  // namespace evodyn
