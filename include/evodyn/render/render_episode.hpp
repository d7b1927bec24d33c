#pragma once
// Films one trial of a task: PNG frames, an MP4 and a filmstrip of evenly spaced
// frames. Frame k shows the state at simulated time k * speed / fps after the
// first step (the latest control step at or before it: when frames come faster
// than control steps, a step's image repeats, so the video keeps true time).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "evodyn/eval/task.hpp"
#include "evodyn/render/camera.hpp"
#include "evodyn/render/image.hpp"
#include "evodyn/render/offscreen_renderer.hpp"

namespace evodyn {

struct FilmSettings {
  double fps = 30.0;
  double speed = 1.0;       // simulated time units per second of video
  double duration = 0.0;    // simulated time to film; 0 = the whole trial
  int frames_every = 10;    // write every Nth frame as PNG (a full trial at every frame is thousands); 0 = none
  bool video = true;        // MP4 when ffmpeg is on PATH
  int filmstrip_frames = 8; // 0 = no filmstrip
  bool time_label = true;   // "t = 12.3" in each frame's corner
  bool trail = true;        // the path of the filmed body so far (the tracked one, else the first under the world)
};

struct FilmSummary {
  int frames = 0;                                   // video frames (whatever was written)
  int png_frames = 0;
  double filmed_time = 0.0;                         // simulated time covered
  std::optional<std::filesystem::path> video;       // written MP4
  std::string video_encoder;
  std::string video_skipped;                        // why there is no video, when there is none
  std::optional<std::filesystem::path> filmstrip;
};

// Receives every video frame as it is drawn (front ends that show frames rather than files).
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Before the first frame: how many frames the film has.
  virtual void begin(int frames) = 0;
  virtual void frame(int index, const RgbImage& image) = 0;
};

// Plays `trial` twice with the same seed: once unrendered to learn its length
// (so the filmstrip can be spaced evenly), once filmed. Writes into `out`:
// frames/frame_00000.png..., video.mp4, filmstrip.png; an empty `out` writes no file (the
// frames then reach only `sink`).
FilmSummary render_episode(const TaskModel& model, std::span<const double> params, std::uint64_t seed, int trial,
                           const RenderSettings& render, const CameraSettings& camera, const FilmSettings& film,
                           const std::filesystem::path& out, FrameSink* sink = nullptr);

}  // namespace evodyn
