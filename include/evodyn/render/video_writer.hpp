#pragma once
// MP4 through an ffmpeg child process fed raw RGB frames on its stdin. The file
// is encoded under a temporary name and renamed when ffmpeg succeeds, so a
// failed or interrupted encode never leaves a truncated video behind.
#include <cstdio>
#include <filesystem>
#include <optional>

#include "evodyn/render/image.hpp"

namespace evodyn {

// The ffmpeg executable found on PATH, if any.
std::optional<std::filesystem::path> find_ffmpeg();

class VideoWriter {
 public:
  // Starts ffmpeg (libx264 when it has it, else its own mpeg4 encoder).
  VideoWriter(const std::filesystem::path& ffmpeg, const std::filesystem::path& out, int width, int height,
              double fps);
  ~VideoWriter();  // an unfinished video is abandoned and its temporary file removed
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const RgbImage& frame);
  // Waits for ffmpeg and renames the video into place; throws Error if ffmpeg failed.
  void finish();
  const char* encoder() const { return encoder_; }

 private:
  std::filesystem::path out_, partial_;
  int width_, height_;
  const char* encoder_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace evodyn
