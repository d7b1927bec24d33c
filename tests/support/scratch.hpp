#pragma once
// A scratch folder of the running test, removed when the test ends, whether its assertions
// passed or not (a destructor, not a line at the end of the test body).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace evodyn::testing {

class ScratchFolder {
 public:
  ScratchFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "scratch";
    for (char& c : name)
      if (c == '/') c = '_';  // parameterized tests name themselves Suite/Name/0
    path_ = std::filesystem::temp_directory_path() / ("evodyn_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace evodyn::testing
