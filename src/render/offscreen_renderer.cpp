#include "evodyn/render/offscreen_renderer.hpp"

#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

// Mesa reads LP_NUM_THREADS when its first context starts; later settings have no effect.
void limit_rasteriser_threads(int threads) {
  static bool mesa_started = false;
  if (mesa_started) return;
  mesa_started = true;
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
}

OSMesaContext as_osmesa(void* context) { return static_cast<OSMesaContext>(context); }

void make_current(void* context, std::vector<unsigned char>& buffer, int width, int height) {
  if (OSMesaGetCurrentContext() == as_osmesa(context)) return;
  if (!OSMesaMakeCurrent(as_osmesa(context), buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw Error("render: OSMesaMakeCurrent failed");
}

float dot3(const float a[3], const float b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

void copy_with_positions(const mjModel* model, const mjData* from, mjData* to) {
  mj_copyData(to, model, from);
  mj_kinematics(model, to);
  mj_comPos(model, to);
  mj_camlight(model, to);
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const RenderSettings& settings)
    : settings_(settings), layout_(copy_model(model)), view_(make_data(model)), planted_feet_(model) {
  if (settings.width < 16 || settings.height < 16 || settings.width > 8192 || settings.height > 8192)
    throw Error("render: width and height must be in [16, 8192], got " + std::to_string(settings.width) + "x" +
                std::to_string(settings.height));
  if (settings.render_threads < 0) throw Error("render: --render-threads must be >= 0");
  if (settings.multisamples < 0 || settings.multisamples > 16) throw Error("render: --multisamples must be in [0, 16]");
  // MuJoCo sizes its offscreen framebuffer from <visual><global offwidth offheight>
  // (640x480 unless the MJCF says otherwise): resize it on our copy to fit the frame.
  layout_->vis.global.offwidth = settings.width;
  layout_->vis.global.offheight = settings.height;
  layout_->vis.quality.offsamples = settings.multisamples;

  limit_rasteriser_threads(settings.render_threads);
  gl_context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_context_) throw Error("render: OSMesaCreateContextExt failed (is Mesa's OSMesa installed?)");
  window_buffer_.resize(static_cast<std::size_t>(settings.width) * settings.height * 4);
  bottom_up_.resize(static_cast<std::size_t>(settings.width) * settings.height * 3);
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  try {
    make_current(gl_context_, window_buffer_, settings.width, settings.height);
    mjv_makeScene(layout_.get(), &scene_, 2000);
    mjr_makeContext(layout_.get(), &context_, settings.height >= 720 ? mjFONTSCALE_150 : mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN) throw Error("render: MuJoCo could not bind its offscreen buffer");
  } catch (...) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    OSMesaDestroyContext(as_osmesa(gl_context_));
    throw;
  }
  mjv_defaultOption(&options_);
  mjv_defaultPerturb(&perturb_);
  scene_.flags[mjRND_SHADOW] = settings.shadows;
  scene_.flags[mjRND_REFLECTION] = settings.reflections;
  scene_.flags[mjRND_SKYBOX] = settings.skybox;
}

OffscreenRenderer::~OffscreenRenderer() {
  // The GL objects are freed in their own context.
  make_current(gl_context_, window_buffer_, settings_.width, settings_.height);
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  OSMesaDestroyContext(as_osmesa(gl_context_));
}

void OffscreenRenderer::render(const mjModel* model, const mjData* data, SceneCamera& camera, const std::string& label,
                               RgbImage& frame, std::span<const WorldPoint> path, double path_width) {
  make_current(gl_context_, window_buffer_, settings_.width, settings_.height);
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  copy_with_positions(model, data, view_.get());
  mjv_updateScene(model, view_.get(), &options_, &perturb_, &camera.aim(view_.get()), mjCAT_ALL, &scene_);
  planted_feet_.colour(model, &scene_);
  if (settings_.floor_grid) add_floor_grid(model, view_.get(), &scene_);
  add_path(path, path_width, &scene_);
  mjr_render(viewport, &scene_, &context_);
  if (!label.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label.c_str(), nullptr, &context_);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  if (frame.width != settings_.width || frame.height != settings_.height)
    frame = RgbImage(settings_.width, settings_.height);
  const std::size_t stride = static_cast<std::size_t>(settings_.width) * 3;
  for (int y = 0; y < settings_.height; ++y)
    std::memcpy(frame.row(y), bottom_up_.data() + (settings_.height - 1 - y) * stride, stride);
}

std::array<double, 2> OffscreenRenderer::project(const double world[3]) const {
  // Both eyes coincide without stereo; mjr_render widens the frustum to the viewport's aspect.
  const mjvGLCamera& eye = scene_.camera[0];
  const float rel[3] = {static_cast<float>(world[0]) - eye.pos[0], static_cast<float>(world[1]) - eye.pos[1],
                        static_cast<float>(world[2]) - eye.pos[2]};
  const float right[3] = {eye.forward[1] * eye.up[2] - eye.forward[2] * eye.up[1],
                          eye.forward[2] * eye.up[0] - eye.forward[0] * eye.up[2],
                          eye.forward[0] * eye.up[1] - eye.forward[1] * eye.up[0]};
  const double depth = dot3(rel, eye.forward);
  const double x_near = dot3(rel, right) * eye.frustum_near / depth;
  const double y_near = dot3(rel, eye.up) * eye.frustum_near / depth;
  const double height_near = eye.frustum_top - eye.frustum_bottom;
  const double half_width = 0.5 * height_near * settings_.width / settings_.height;
  const double x = (x_near - (eye.frustum_center - half_width)) / (2.0 * half_width) * settings_.width;
  const double y_up = (y_near - eye.frustum_bottom) / height_near * settings_.height;
  return {x, settings_.height - y_up};
}

}  // namespace evodyn
