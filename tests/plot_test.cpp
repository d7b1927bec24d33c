#include "evodyn/io/plot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "evodyn/base/error.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

struct PngSize {
  std::uint32_t width = 0, height = 0;
};

std::uint32_t big_endian(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// Checks the PNG signature and the IHDR chunk that must come first; returns its size.
PngSize read_png_header(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_GE(bytes.size(), 24u);
  if (bytes.size() < 24) return {};
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  EXPECT_TRUE(std::equal(signature, signature + 8, u)) << "not a PNG signature";
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  return {big_endian(u + 16), big_endian(u + 20)};
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  }
  testing::ScratchFolder scratch_;
  const fs::path& dir_ = scratch_.path();
};

Figure sample_figure() {
  Figure f;
  f.title = "It's a \"quoted\" title; system('touch pwned')";
  f.xlabel = "generation";
  f.ylabel = "error";
  f.width = 640;
  f.height = 360;
  f.log_y = true;
  Series s;
  s.title = "mean";
  for (int i = 1; i <= 20; ++i) {
    s.x.push_back(i);
    s.y.push_back(1000.0 * std::exp(-0.2 * i));
  }
  f.series.push_back(s);
  return f;
}

TEST_F(PlotTest, WritesAValidPngOfTheRequestedSizeAndLeavesNoTemporaryFile) {
  const fs::path out = dir_ / "fitness.png";
  save_png(out, sample_figure());
  const PngSize size = read_png_header(out);
  EXPECT_EQ(size.width, 640u);
  EXPECT_EQ(size.height, 360u);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "fitness.png");
  }
  EXPECT_EQ(files, 1u);
  // The title's quotes were escaped: gnuplot did not run the embedded command.
  EXPECT_FALSE(fs::exists("pwned"));
}

TEST_F(PlotTest, StacksPanelsWithObjectsAndLabelsIntoOneImage) {
  Figure gait;
  gait.ytic_labels = {"L1", "L2", "L3"};
  gait.boxes = {{0, -0.4, 2, 0.4}, {1, 0.6, 3, 1.4, "#d62728"}};
  Figure arena = sample_figure();
  arena.log_y = false;
  arena.equal_axes = true;
  arena.circles = {{0, 0, 5}, {10, 10, 2, "blue", false}};
  arena.xrange = std::make_pair(-20.0, 30.0);
  const fs::path out = dir_ / "panels.png";
  save_png(out, {gait, arena}, 500, 900);
  const PngSize size = read_png_header(out);
  EXPECT_EQ(size.width, 500u);
  EXPECT_EQ(size.height, 900u);
}

TEST_F(PlotTest, MissingOutputFolderIsAnErrorNamingThePath) {
  const fs::path out = dir_ / "no_such_folder" / "fitness.png";
  try {
    save_png(out, sample_figure());
    FAIL() << "expected evodyn::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos) << e.what();
  }
}

TEST_F(PlotTest, MismatchedSeriesAndUnknownStylesAreRejected) {
  Figure f = sample_figure();
  f.series[0].y.pop_back();
  EXPECT_THROW(save_png(dir_ / "a.png", f), Error);
  f = sample_figure();
  f.series[0].style = "lines; !rm";
  EXPECT_THROW(save_png(dir_ / "b.png", f), Error);
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
  EXPECT_FALSE(fs::exists(dir_ / "b.png.tmp.png"));
}

}  // namespace
}  // namespace evodyn
