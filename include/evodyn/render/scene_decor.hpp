#pragma once
// Geoms the renderer adds to a scene that the model does not hold: grid lines on
// the floor, so motion reads against the ground even when the camera follows the
// body, and the path a body has travelled (the chemotaxis agent's route to the
// patch). They are drawn, never simulated.
#include <mujoco/mujoco.h>

#include <array>
#include <span>
#include <vector>

namespace evodyn {

using WorldPoint = std::array<double, 3>;

// Grid lines on every finite plane of the world body, spaced at a round number
// (1, 2 or 5 x a power of ten) near a third of the plane's smaller half-size.
void add_floor_grid(const mjModel* model, const mjData* data, mjvScene* scene);
// A polyline through `points`, slightly above them; geoms beyond the scene's
// capacity are left out.
void add_path(std::span<const WorldPoint> points, double width, mjvScene* scene);

// The grid spacing for a plane of these half-sizes.
double grid_spacing(double half_x, double half_y);

// Feet on the ground drawn dark: the leg naming convention (top of mjcf/insect.xml) pairs each
// equality pin_LABEL with the geom foot_LABEL, and a foot is down while its pin is active in
// the model an episode shows (its private copy, which switches the pins).
class PlantedFeet {
 public:
  explicit PlantedFeet(const mjModel* model);
  void colour(const mjModel* shown, mjvScene* scene) const;

 private:
  struct Foot {
    int pin, geom;
  };
  std::vector<Foot> feet_;
};

}  // namespace evodyn
