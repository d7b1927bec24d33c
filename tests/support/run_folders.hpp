#pragma once
// What the tests compare between run folders: a resumed run must end with the files of the
// uninterrupted one (log.csv without its wall-time column), and no run may leave a temporary.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "evodyn/base/read_file.hpp"

namespace evodyn::testing {

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// log.csv without `seconds`, its last column and the only one that differs between identical runs.
inline std::string log_without_seconds(const std::filesystem::path& dir) {
  std::string out;
  for (const auto& line : lines_of(read_file(dir / "log.csv"))) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// Files under `dir` named as evodyn names what it is still writing (x.tmp, video.mp4.tmp.mp4, ...).
inline std::vector<std::filesystem::path> temporary_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  if (!std::filesystem::exists(dir)) return found;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".tmp") || name.find(".tmp.") != std::string::npos) found.push_back(entry.path());
  }
  return found;
}

// The results of run folder `dir` are those of `whole`, which ran uninterrupted.
inline void expect_same_results(const std::filesystem::path& whole, const std::filesystem::path& dir) {
  EXPECT_EQ(read_file(whole / "best.json"), read_file(dir / "best.json"));
  EXPECT_EQ(read_file(whole / "structures.json"), read_file(dir / "structures.json"));
  EXPECT_EQ(log_without_seconds(whole), log_without_seconds(dir));
}

}  // namespace evodyn::testing
