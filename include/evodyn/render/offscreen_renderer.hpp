#pragma once
// Headless OpenGL rendering of MuJoCo scenes through OSMesa (Mesa's software
// rasteriser, llvmpipe). One renderer owns one GL context and must be used from
// the thread that made it.
//
// Threads: llvmpipe starts its own rasteriser threads, one per core by default,
// which would fight an `evodyn evolve` running beside a render. The first
// renderer of a process sets LP_NUM_THREADS to `render_threads` before Mesa
// starts; Mesa reads it once, so later renderers share that count.
#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/render/camera.hpp"
#include "evodyn/render/image.hpp"
#include "evodyn/render/scene_decor.hpp"

namespace evodyn {

struct RenderSettings {
  int width = 640;
  int height = 480;
  int render_threads = 1;
  // Off by default: at 640x480 llvmpipe renders ~3x faster without them, and the
  // behaviour (where the body is, which feet are down) reads as well.
  bool shadows = false;
  bool reflections = false;
  bool skybox = false;
  int multisamples = 4;  // anti-aliasing samples per pixel (MuJoCo's default); 0 = none
  bool floor_grid = true;
};

// Copies `from` into `to` and recomputes body, centre-of-mass, camera and light
// positions from qpos. A task may show a state whose derived positions are stale:
// right after a reset, before any step, lights sit at the origin (an unlit frame)
// and subtree centres at zero; after mj_step, bodies lag qpos by a step. The copy
// shows exactly the configuration qpos holds, without touching the task's data.
void copy_with_positions(const mjModel* model, const mjData* from, mjData* to);

class OffscreenRenderer {
 public:
  // `model` gives sizes, meshes and textures; the frames may be drawn from any
  // model with the same structure (a task's copy whose colours it changes).
  OffscreenRenderer(const mjModel* model, const RenderSettings& settings);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws the state into `frame` (resized once to width x height); `label`, if
  // not empty, is written in the top-left corner; `path`, if not empty, is drawn
  // as a line `path_width` thick.
  void render(const mjModel* model, const mjData* data, SceneCamera& camera, const std::string& label,
              RgbImage& frame, std::span<const WorldPoint> path = {}, double path_width = 0.0);

  // Pixel (x right, y down, pixel centres at .5) where a world point appears in
  // the last rendered frame.
  std::array<double, 2> project(const double world[3]) const;

  int width() const { return settings_.width; }
  int height() const { return settings_.height; }

 private:
  RenderSettings settings_;
  ModelPtr layout_;  // copy with the offscreen buffer sized to the frame
  DataPtr view_;     // the state being drawn, with its positions recomputed (see render)
  void* gl_context_ = nullptr;
  std::vector<unsigned char> window_buffer_;  // OSMesa's own framebuffer (unused: MuJoCo draws offscreen)
  std::vector<unsigned char> bottom_up_;      // readPixels output before the row flip
  mjvScene scene_;
  mjrContext context_;
  mjvOption options_;
  mjvPerturb perturb_;
  PlantedFeet planted_feet_;
};

}  // namespace evodyn
