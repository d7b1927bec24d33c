#include "evodyn/render/render_episode.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "evodyn/base/error.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/render/png_file.hpp"
#include "evodyn/render/video_writer.hpp"

namespace evodyn {
namespace {

class TimeSpan : public StepObserver {
 public:
  void on_step(const mjModel*, const mjData*, double time) override {
    if (!seen_) first_ = time;
    seen_ = true;
    last_ = time;
    ++steps_;
  }
  bool seen() const { return seen_; }
  long steps() const { return steps_; }
  double length() const { return last_ - first_; }

 private:
  bool seen_ = false;
  double first_ = 0.0, last_ = 0.0;
  long steps_ = 0;
};

// Enough points for a smooth line; more would only cost geoms.
constexpr long kMaxTrailPoints = 500;

// Film frames to keep for the strip: `count` indices spread evenly over [0, frames).
std::vector<int> filmstrip_indices(int frames, int count) {
  std::vector<int> indices;
  if (count <= 0 || frames <= 0) return indices;
  if (count == 1 || frames == 1) return {0};
  for (int i = 0; i < count; ++i)
    indices.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (frames - 1) / (count - 1))));
  return indices;
}

class FrameRecorder : public StepObserver {
 public:
  FrameRecorder(const RenderSettings& render, const CameraSettings& camera, const FilmSettings& film, int frames,
                long steps, const std::filesystem::path& out, FrameSink* sink)
      : render_(render), camera_settings_(camera), film_(film), frames_(frames), out_(out), sink_(sink),
        strip_indices_(filmstrip_indices(frames, film.filmstrip_frames)),
        trail_stride_((steps + kMaxTrailPoints - 1) / kMaxTrailPoints) {
    if (film.trail) trail_.reserve(static_cast<std::size_t>(steps / trail_stride_ + 2));
    if (sink_) sink_->begin(frames);
    if (out.empty()) {
      summary_.video_skipped = "no output folder";
    } else if (film.video) {
      if (const auto ffmpeg = find_ffmpeg())
        video_ = std::make_unique<VideoWriter>(*ffmpeg, out / "video.mp4", render.width, render.height, film.fps);
      else
        summary_.video_skipped = "ffmpeg is not on PATH";
    } else {
      summary_.video_skipped = "disabled (--no-video)";
    }
    if (!out.empty() && film.frames_every > 0) create_output_folder(out / "frames");
  }

  void on_step(const mjModel* model, const mjData* data, double time) override {
    // Every step, so a stop is prompt; unwinding abandons the video and leaves whole frames only.
    throw_if_stop_requested();
    if (!renderer_) {
      renderer_ = std::make_unique<OffscreenRenderer>(model, render_);
      camera_.emplace(model, camera_settings_);
      positions_ = make_data(model);
      subject_ = camera_->body() >= 0 ? camera_->body() : first_body_under_world(model);
      // Thin against the whole scene: ~2 px across a 5 px chemotaxis agent, ~0.2 under the 30-unit walker.
      trail_width_ = 0.002 * model->stat.extent;
      start_ = time;
    }
    const bool keep = film_.trail && subject_ >= 0 && step_++ % trail_stride_ == 0;
    if (keep) trail_.push_back(position_of_subject(model, data));
    bool drawn = false;
    const double interval = film_.speed / film_.fps;
    // The tolerance absorbs rounding in the task's accumulated time.
    while (next_ < frames_ && next_ * interval <= (time - start_) + 1e-6 * interval) {
      if (!drawn) {
        draw(model, data, time - start_);
        drawn = true;
      }
      emit(next_++);
    }
  }

  FilmSummary finish() {
    if (video_) {
      video_->finish();
      summary_.video = out_ / "video.mp4";
      summary_.video_encoder = video_->encoder();
      video_.reset();
    }
    if (!out_.empty() && !strip_.empty()) {
      summary_.filmstrip = out_ / "filmstrip.png";
      write_png(*summary_.filmstrip, side_by_side(strip_, 4, 255));
    }
    summary_.frames = next_;
    summary_.filmed_time = next_ > 0 ? (next_ - 1) * film_.speed / film_.fps : 0.0;
    return summary_;
  }

 private:
  void draw(const mjModel* model, const mjData* data, double elapsed) {
    label_.clear();
    if (film_.time_label) {
      char text[32];
      std::snprintf(text, sizeof text, "t = %.1f", elapsed);
      label_ = text;
    }
    if (!film_.trail || subject_ < 0) {
      renderer_->render(model, data, *camera_, label_, frame_);
      return;
    }
    // The line runs up to the body's present position (capacity was reserved for it).
    trail_.push_back(position_of_subject(model, data));
    renderer_->render(model, data, *camera_, label_, frame_, trail_, trail_width_);
    trail_.pop_back();
  }

  WorldPoint position_of_subject(const mjModel* model, const mjData* data) {
    copy_with_positions(model, data, positions_.get());
    const mjtNum* p = positions_->subtree_com + 3 * subject_;
    return {p[0], p[1], p[2]};
  }

  void emit(int index) {
    if (sink_) sink_->frame(index, frame_);
    if (out_.empty()) return;
    if (film_.frames_every > 0 && index % film_.frames_every == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", index);
      write_png(out_ / "frames" / name, frame_);
      ++summary_.png_frames;
    }
    if (video_) video_->write(frame_);
    // Repeated indices (fewer frames than strip slots) repeat the frame in the strip.
    for (int wanted : strip_indices_)
      if (wanted == index) strip_.push_back(shrink(frame_, 2));
  }

  RenderSettings render_;
  CameraSettings camera_settings_;
  FilmSettings film_;
  int frames_;
  std::filesystem::path out_;
  FrameSink* sink_;
  std::vector<int> strip_indices_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<VideoWriter> video_;
  std::optional<SceneCamera> camera_;
  long trail_stride_;
  int subject_ = -1;
  long step_ = 0;
  double trail_width_ = 0.0;
  std::vector<WorldPoint> trail_;
  DataPtr positions_;  // scratch for the subject's current position
  double start_ = 0.0;
  int next_ = 0;
  RgbImage frame_;
  std::string label_;
  std::vector<RgbImage> strip_;
  FilmSummary summary_;
};

}  // namespace

FilmSummary render_episode(const TaskModel& model, std::span<const double> params, std::uint64_t seed, int trial,
                           const RenderSettings& render, const CameraSettings& camera, const FilmSettings& film,
                           const std::filesystem::path& out, FrameSink* sink) {
  if (!(film.fps > 0.0 && film.fps <= 240.0)) throw Error("render: --fps must be in (0, 240]");
  if (!(film.speed > 0.0)) throw Error("render: --speed must be positive");
  if (film.duration < 0.0) throw Error("render: --duration must be >= 0");
  if (film.frames_every < 0) throw Error("render: --frames-every must be >= 0");
  if (!out.empty()) create_output_folder(out);

  const auto episode = model.start_episode();
  TimeSpan span;
  Rng probe(seed);
  episode->play(params, probe, trial, span);
  if (!span.seen()) throw Error("render: the task played no steps");
  const double length = film.duration > 0.0 ? std::min(film.duration, span.length()) : span.length();
  const double interval = film.speed / film.fps;
  const int frames = static_cast<int>(std::floor(length / interval + 1e-6)) + 1;

  FrameRecorder recorder(render, camera, film, frames, span.steps(), out, sink);
  Rng rng(seed);
  episode->play(params, rng, trial, recorder);
  return recorder.finish();
}

}  // namespace evodyn
