// Rendering a real task: a chemotaxis agent driven straight by a hand-made
// controller appears on the frames where the simulation puts it, and
// `evodyn render` films a genome file into the promised outputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "evodyn/io/genome_file.hpp"
#include "evodyn/render/offscreen_renderer.hpp"
#include "evodyn/render/png_file.hpp"
#include "evodyn/eval/task.hpp"
#include "support/cli_runner.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/pixel_centroid.hpp"

namespace evodyn {
namespace {

Config single_sensor_config() {
  Config config = evodyn::testing::defaults("chemotaxis");
  config.set("task.architecture", std::string("single5"));
  return config;
}

// The single-sensor network with both motor outputs saturated on (thresholds far
// below zero): the agent drives straight ahead at top speed from its start.
std::vector<double> straight_ahead_parameters() {
  const int n = 5;
  std::vector<double> p(2 * n + n * n, 0.0);
  for (int i = 0; i < n; ++i) p[i] = 1.0;
  p[n + 1] = p[n + 2] = -16.0;
  return p;
}

// The agent's body is the only saturated blue in the arena.
testing_support::Centroid blue_centre(const RgbImage& image) {
  return testing_support::pixel_centroid(image, [](int r, int g, int b) { return b > 120 && b > r + 60 && b > g + 40; });
}

// Renders every 100th step and checks the agent against the camera's projection.
class ProjectionCheck : public StepObserver {
 public:
  void on_step(const mjModel* model, const mjData* data, double) override {
    if (step_++ % 100 != 0) return;
    if (!renderer_) {
      RenderSettings settings;
      settings.width = settings.height = 240;
      renderer_ = std::make_unique<OffscreenRenderer>(model, settings);
      camera_ = std::make_unique<SceneCamera>(model, CameraSettings{});
      agent_ = mj_name2id(model, mjOBJ_BODY, "agent");
    }
    renderer_->render(model, data, *camera_, "", frame_);
    if (step_ == 1) patch_colour_ = pixel_at_patch_centre(model);
    const testing_support::Centroid seen = blue_centre(frame_);
    const auto expected = renderer_->project(data->xpos + 3 * agent_);
    EXPECT_GT(seen.count, 10) << "step " << step_;
    EXPECT_NEAR(seen.x, expected[0], 2.0) << "step " << step_;
    EXPECT_NEAR(seen.y, expected[1], 2.0) << "step " << step_;
    track_.push_back({data->xpos[3 * agent_], data->xpos[3 * agent_ + 1], seen.x, seen.y});
  }
  std::vector<std::array<double, 4>> track_;  // world x, y; pixel x, y
  std::array<int, 3> patch_colour_{};            // first frame, where the patch centre projects

 private:
  std::array<int, 3> pixel_at_patch_centre(const mjModel* model) const {
    const double centre[3] = {custom_numeric(model, "patch_x", 0), custom_numeric(model, "patch_y", 0), 0.1};
    const auto p = renderer_->project(centre);
    const std::uint8_t* px = frame_.row(static_cast<int>(p[1])) + 3 * static_cast<int>(p[0]);
    return {px[0], px[1], px[2]};
  }

  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<SceneCamera> camera_;
  RgbImage frame_;
  int agent_ = -1;
  int step_ = 0;
};

TEST(RenderChemotaxis, AgentIsDrawnWhereTheSimulationPutsIt) {
  const auto task = evodyn::testing::make_task(single_sensor_config());
  ProjectionCheck check;
  Rng rng(1);
  task->play(straight_ahead_parameters(), rng, 0, check);
  ASSERT_GE(check.track_.size(), 5u);
  const auto& first = check.track_.front();
  const auto& last = check.track_.back();
  // The overhead camera has +x to the right and +y up the image.
  const double world_dx = last[0] - first[0], world_dy = last[1] - first[1];
  ASSERT_GT(std::hypot(world_dx, world_dy), 50.0) << "the hand-made controller must move the agent";
  EXPECT_GT((last[2] - first[2]) * world_dx, 0.0);
  EXPECT_LT((last[3] - first[3]) * world_dy, 0.0);
  // The simulation drops the display-only geoms; the frames must still show them.
  const auto [r, g, b] = check.patch_colour_;
  EXPECT_GT(g, r + 40) << "the food patch is not drawn";
  EXPECT_GT(g, b + 40) << "the food patch is not drawn";
}

class RenderCli : public testing::CliTest {
 protected:
  void SetUp() override { testing::write_genome_file(root_ / "genome.json", single_sensor_config(), straight_ahead_parameters()); }
};

TEST_F(RenderCli, FilmsAGenomeIntoFramesAndAFilmstrip) {
  const testing::CliOutcome result = run("render --genome " + (root_ / "genome.json").string() + " --out " + (root_ / "film").string() +
                          " --width 96 --height 72 --fps 5 --speed 5 --duration 20 --frames-every 5 --no-video");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("filmed 21 frames"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("--no-video"), std::string::npos) << result.out;
  for (const char* frame : {"frame_00000.png", "frame_00005.png", "frame_00020.png"})
    EXPECT_TRUE(std::filesystem::exists(root_ / "film" / "frames" / frame)) << frame;
  EXPECT_FALSE(std::filesystem::exists(root_ / "film" / "video.mp4"));
  const RgbImage strip = read_png(root_ / "film" / "filmstrip.png");
  EXPECT_EQ(strip.width, 8 * 48 + 7 * 4);
  EXPECT_EQ(strip.height, 36);
}

TEST_F(RenderCli, BadRequestsAreOneLineErrors) {
  const std::string base = "render --genome " + (root_ / "genome.json").string() + " --out " + (root_ / "bad").string();
  testing::CliOutcome result = run(base + " --track torso");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("--track torso"), std::string::npos) << result.err;
  result = run(base + " --lesion");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("--lesion"), std::string::npos) << result.err;
  result = run(base + " --trial 9");
  EXPECT_EQ(result.status, 1);
  EXPECT_NE(result.err.find("trial 9"), std::string::npos) << result.err;
}

TEST_F(RenderCli, HelpListsEveryOption) {
  const testing::CliOutcome result = run("render --help");
  ASSERT_EQ(result.status, 0);
  for (const char* option : {"--genome", "--model", "--out", "--width", "--height", "--fps", "--speed", "--duration",
                             "--trial", "--seed", "--camera-distance", "--azimuth", "--elevation", "--track",
                             "--no-video", "--frames-every", "--filmstrip-frames", "--render-threads", "--lesion",
                             "--multisamples", "--shadows", "--no-trail", "--no-grid", "--no-label"})
    EXPECT_NE(result.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace evodyn
