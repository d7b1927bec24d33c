#include "evodyn/render/video_writer.hpp"

#include <csignal>
#include <cstdlib>
#include <sstream>
#include <string>
#include <unistd.h>

#include "evodyn/base/error.hpp"

namespace evodyn {
namespace {

// Quoted for /bin/sh, which popen runs: any byte but ' is literal inside '...'.
std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

bool has_libx264(const std::filesystem::path& ffmpeg) {
  const std::string command = shell_quote(ffmpeg.string()) + " -hide_banner -encoders 2>/dev/null";
  std::FILE* listing = popen(command.c_str(), "r");
  if (!listing) return false;
  std::string text;
  char chunk[4096];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, listing)) > 0;) text.append(chunk, n);
  pclose(listing);
  return text.find(" libx264 ") != std::string::npos;
}

}  // namespace

std::optional<std::filesystem::path> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream folders(path);
  for (std::string folder; std::getline(folders, folder, ':');) {
    if (folder.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(folder) / "ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) return candidate;
  }
  return std::nullopt;
}

VideoWriter::VideoWriter(const std::filesystem::path& ffmpeg, const std::filesystem::path& out, int width,
                         int height, double fps)
    : out_(out), partial_(out.string() + ".tmp.mp4"), width_(width), height_(height),
      encoder_(has_libx264(ffmpeg) ? "libx264" : "mpeg4") {
  // A dying ffmpeg must surface as a failed write (an Error), not kill evodyn with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  std::ostringstream command;
  command << shell_quote(ffmpeg.string()) << " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s "
          << width << "x" << height << " -r " << fps
          << " -i - -pix_fmt yuv420p -vf "
          << shell_quote("scale=trunc(iw/2)*2:trunc(ih/2)*2") << " -vcodec " << encoder_;
  if (std::string(encoder_) == "mpeg4") command << " -q:v 3";  // its default bitrate is blocky
  command << " " << shell_quote(partial_.string());
  pipe_ = popen(command.str().c_str(), "w");
  if (!pipe_) throw Error(out.string() + ": cannot start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (!pipe_) return;
  pclose(pipe_);
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
}

void VideoWriter::write(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_) throw Error(out_.string() + ": frame size changed");
  if (std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), pipe_) != frame.pixels.size())
    throw Error(out_.string() + ": ffmpeg stopped reading frames");
}

void VideoWriter::finish() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) {
    std::error_code ignored;
    std::filesystem::remove(partial_, ignored);
    throw Error(out_.string() + ": ffmpeg failed (exit status " + std::to_string(status) + ")");
  }
  std::filesystem::rename(partial_, out_);
}

}  // namespace evodyn
