#include "evodyn/render/video_writer.hpp"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "evodyn/base/error.hpp"
#include "evodyn/base/shell_word.hpp"
#include "evodyn/base/stop_request.hpp"

namespace evodyn {
namespace {

// ffmpeg's last message, which ends with its reason ("Error closing file x.tmp.mp4: File too
// large"); only the reason, since the file it names is the temporary. Empty when it logged none.
std::string reason_logged_in(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  const auto colon = last.rfind(": ");
  return colon == std::string::npos ? last : last.substr(colon + 2);
}

bool has_libx264(const std::filesystem::path& ffmpeg) {
  const std::string command = shell_word(ffmpeg.string()) + " -hide_banner -encoders 2>/dev/null";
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
    : out_(out), partial_(out.string() + ".tmp.mp4"), log_(out.string() + ".tmp.log"), pending_video_(partial_),
      pending_log_(log_), width_(width), height_(height),
      encoder_(has_libx264(ffmpeg) ? "libx264" : "mpeg4") {
  // A dying ffmpeg must surface as a failed write (an Error), not kill evodyn with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  std::ostringstream command;
  command << shell_word(ffmpeg.string()) << " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s "
          << width << "x" << height << " -r " << fps
          << " -i - -pix_fmt yuv420p -vf "
          << shell_word("scale=trunc(iw/2)*2:trunc(ih/2)*2") << " -vcodec " << encoder_;
  if (std::string(encoder_) == "mpeg4") command << " -q:v 3";  // its default bitrate is blocky
  command << " " << shell_word(partial_.string()) << " 2>" << shell_word(log_.string());
  pipe_ = popen(command.str().c_str(), "w");
  if (!pipe_) throw Error(out.string() + ": cannot start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (pipe_) wait_for_ffmpeg();
  remove_temporaries();
}

void VideoWriter::remove_temporaries() const {
  std::error_code ignored;
  std::filesystem::remove(partial_, ignored);
  std::filesystem::remove(log_, ignored);
}

int VideoWriter::wait_for_ffmpeg() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  return status;
}

void VideoWriter::fail(const std::string& what, int status) {
  const std::string reason = reason_logged_in(log_);
  remove_temporaries();
  throw_if_stop_requested();
  throw Error(out_.string() + ": " + what + ": " +
              (reason.empty() ? "exit status " + std::to_string(status) : reason));
}

void VideoWriter::write(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_) throw Error(out_.string() + ": frame size changed");
  if (std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), pipe_) != frame.pixels.size())
    fail("ffmpeg stopped reading frames", wait_for_ffmpeg());
}

void VideoWriter::finish() {
  // A flush error is a failed write too: the last frames would be missing from the video.
  if (std::fflush(pipe_) != 0) fail("ffmpeg stopped reading frames", wait_for_ffmpeg());
  // ffmpeg 5 exits 0 when it cannot write the trailer or close the file (a full disk, ulimit -f):
  // at -loglevel error any message it logs is a failure.
  const int status = wait_for_ffmpeg();
  if (status != 0 || !reason_logged_in(log_).empty()) fail("ffmpeg could not encode it", status);
  std::error_code error;
  std::filesystem::rename(partial_, out_, error);
  if (error) {
    remove_temporaries();
    throw Error(out_.string() + ": cannot rename into place: " + error.message());
  }
  std::filesystem::remove(log_, error);
}

}  // namespace evodyn
