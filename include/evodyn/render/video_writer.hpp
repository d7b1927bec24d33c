#pragma once
// MP4 through an ffmpeg child process fed raw RGB frames on its stdin. The file
// is encoded under a temporary name and renamed when ffmpeg succeeds, so a
// failed or interrupted encode never leaves a truncated video behind. ffmpeg's
// messages go to a log beside it, and a failure is one Error naming the video and
// ffmpeg's reason (e.g. "File too large" past the file-size limit).
#include <cstdio>
#include <filesystem>
#include <optional>

#include "evodyn/base/pending_file.hpp"
#include "evodyn/render/image.hpp"

namespace evodyn {

// The ffmpeg executable found on PATH, if any.
std::optional<std::filesystem::path> find_ffmpeg();

class VideoWriter {
 public:
  // Starts ffmpeg (libx264 when it has it, else its own mpeg4 encoder).
  VideoWriter(const std::filesystem::path& ffmpeg, const std::filesystem::path& out, int width, int height,
              double fps);
  ~VideoWriter();  // an unfinished video is abandoned and its temporary files removed
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const RgbImage& frame);
  // Waits for ffmpeg and renames the video into place; throws Error if ffmpeg failed.
  void finish();
  const char* encoder() const { return encoder_; }

 private:
  // Closes ffmpeg's input and waits for it; its exit status.
  int wait_for_ffmpeg();
  // Removes the temporaries and throws the reason ffmpeg logged (or StopRequested, when
  // ffmpeg only stopped because the user's Ctrl-C reached it too).
  [[noreturn]] void fail(const std::string& what, int status);
  void remove_temporaries() const;

  std::filesystem::path out_, partial_, log_;
  PendingFile pending_video_, pending_log_;
  int width_, height_;
  const char* encoder_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace evodyn
