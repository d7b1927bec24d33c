// Off-screen rendering: frames show the scene the simulation describes (a body
// moved in the world moves the same way on the image), at any frame size, and
// the episode filmer writes the frames, strip and video it promises.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "evodyn/base/error.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/render/offscreen_renderer.hpp"
#include "evodyn/render/png_file.hpp"
#include "evodyn/render/scene_decor.hpp"
#include "evodyn/render/render_episode.hpp"
#include "evodyn/render/video_writer.hpp"
#include "support/experiments.hpp"
#include "support/pixel_centroid.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

// A red box on a grey floor; the offscreen buffer is deliberately smaller than
// the frames rendered below.
const char* kScene = R"(
<mujoco>
  <visual><global offwidth="64" offheight="48"/></visual>
  <worldbody>
    <light pos="0 0 10" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" rgba="0.5 0.5 0.5 1"/>
    <body name="cart" pos="0 0 0.3">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="z" type="slide" axis="0 0 1"/>
      <geom type="box" size="0.25 0.25 0.25" rgba="1 0 0 1"/>
    </body>
  </worldbody>
</mujoco>)";

using testing_support::Centroid;

// Centre of the pixels that are clearly red (the box; the floor is grey).
Centroid red_centroid(const RgbImage& image) {
  return testing_support::pixel_centroid(image, [](int r, int g, int b) { return r > 100 && r > 2 * g && r > 2 * b; });
}

double variance(const RgbImage& image) {
  double sum = 0, sum2 = 0;
  for (std::uint8_t v : image.pixels) {
    sum += v;
    sum2 += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(image.pixels.size());
  return sum2 / n - (sum / n) * (sum / n);
}

class RenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = load_model_from_string(kScene, "render fixture");
    data_ = make_data(model_.get());
  }
  void place(double x, double z) {
    data_->qpos[0] = x;
    data_->qpos[1] = z;
    mj_forward(model_.get(), data_.get());
  }
  RenderSettings small() const {
    RenderSettings s;
    s.width = 160;
    s.height = 120;
    return s;
  }
  CameraSettings fixed() const {
    CameraSettings c;
    c.track = "world";
    c.distance = 6.0;
    c.elevation = -20.0;
    return c;
  }
  ModelPtr model_;
  DataPtr data_;
};

TEST_F(RenderTest, FrameIsNotBlankAndShowsTheBody) {
  OffscreenRenderer renderer(model_.get(), small());
  SceneCamera camera(model_.get(), fixed());
  RgbImage frame;
  place(0, 0);
  renderer.render(model_.get(), data_.get(), camera, "", frame);
  ASSERT_EQ(frame.width, 160);
  ASSERT_EQ(frame.height, 120);
  EXPECT_GT(variance(frame), 100.0);
  EXPECT_GT(red_centroid(frame).count, 50);
}

TEST_F(RenderTest, BodyAppearsWhereTheCameraProjectsIt) {
  OffscreenRenderer renderer(model_.get(), small());
  SceneCamera camera(model_.get(), fixed());
  RgbImage frame;
  double previous_x = -1;
  for (double x : {-1.0, 0.0, 1.0}) {
    place(x, 0);
    renderer.render(model_.get(), data_.get(), camera, "", frame);
    const Centroid c = red_centroid(frame);
    const auto expected = renderer.project(data_->xpos + 3);
    ASSERT_GT(c.count, 20) << "x = " << x;
    EXPECT_NEAR(c.x, expected[0], 3.0) << "x = " << x;
    EXPECT_NEAR(c.y, expected[1], 3.0) << "x = " << x;
    EXPECT_GT(c.x, previous_x + 10) << "moving +x in the world must move right on the image";
    previous_x = c.x;
  }
  // Rows come bottom-up from OpenGL: a body raised in the world must rise on the image.
  place(0, 0);
  renderer.render(model_.get(), data_.get(), camera, "", frame);
  const double low_y = red_centroid(frame).y;
  place(0, 1);
  renderer.render(model_.get(), data_.get(), camera, "", frame);
  EXPECT_LT(red_centroid(frame).y, low_y - 10);
}

TEST_F(RenderTest, StaleDerivedPositionsAreRecomputedFromQpos) {
  OffscreenRenderer renderer(model_.get(), small());
  SceneCamera camera(model_.get(), fixed());
  RgbImage frame;
  data_->qpos[0] = 1.0;  // as a task shows its state right after a reset: no mj_forward yet
  renderer.render(model_.get(), data_.get(), camera, "", frame);
  const Centroid seen = red_centroid(frame);
  mj_forward(model_.get(), data_.get());
  const auto expected = renderer.project(data_->xpos + 3);
  ASSERT_GT(seen.count, 20);
  EXPECT_NEAR(seen.x, expected[0], 3.0);
  EXPECT_NEAR(seen.y, expected[1], 3.0);
}

TEST_F(RenderTest, FramesLargerThanTheModelsOffscreenBufferAreWhole) {
  RenderSettings large;
  large.width = 320;
  large.height = 240;  // the fixture's buffer is 64x48
  OffscreenRenderer renderer(model_.get(), large);
  CameraSettings corner = fixed();
  SceneCamera camera(model_.get(), corner);
  RgbImage frame;
  place(1.5, 0);  // to the right of centre: outside a 64x48 corner
  renderer.render(model_.get(), data_.get(), camera, "", frame);
  const Centroid c = red_centroid(frame);
  const auto expected = renderer.project(data_->xpos + 3);
  ASSERT_GT(c.count, 100);
  EXPECT_NEAR(c.x, expected[0], 3.0);
  EXPECT_NEAR(c.y, expected[1], 3.0);
  EXPECT_GT(c.x, 200);
}

TEST_F(RenderTest, TrackingCameraKeepsTheBodyCentred) {
  OffscreenRenderer renderer(model_.get(), small());
  CameraSettings follow = fixed();
  follow.track = "cart";
  SceneCamera camera(model_.get(), follow);
  RgbImage frame;
  for (double x : {-3.0, 0.0, 4.0}) {
    place(x, 0);
    renderer.render(model_.get(), data_.get(), camera, "", frame);
    const Centroid c = red_centroid(frame);
    EXPECT_NEAR(c.x, 80, 2.0) << "x = " << x;
    EXPECT_NEAR(c.y, 60, 2.0) << "x = " << x;
  }
}

TEST_F(RenderTest, DefaultCameraFollowsABodyOnAnOpenFloorAndRejectsUnknownNames) {
  EXPECT_EQ(tracked_body(model_.get(), CameraSettings{}), mj_name2id(model_.get(), mjOBJ_BODY, "cart"));
  const ModelPtr arena = load_model_from_string(
      R"(<mujoco><worldbody><geom type="plane" size="5 5 .1"/><geom type="box" pos="5 0 0" size=".1 5 .2"/>
         <body name="agent"><joint type="slide" axis="1 0 0"/><geom size=".5"/></body></worldbody></mujoco>)",
      "arena fixture");
  EXPECT_EQ(tracked_body(arena.get(), CameraSettings{}), -1) << "an arena is filmed whole";
  EXPECT_EQ(tracked_body(model_.get(), fixed()), -1);
  CameraSettings wrong;
  wrong.track = "torso";
  try {
    tracked_body(model_.get(), wrong);
    FAIL() << "an unknown body must be an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("torso"), std::string::npos);
  }
}

TEST_F(RenderTest, LabelIsDrawnIntoTheFrame) {
  OffscreenRenderer renderer(model_.get(), small());
  SceneCamera camera(model_.get(), fixed());
  RgbImage plain, labelled;
  place(0, 0);
  renderer.render(model_.get(), data_.get(), camera, "", plain);
  renderer.render(model_.get(), data_.get(), camera, "t = 1.0", labelled);
  int changed_top_left = 0, changed_elsewhere = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width * 3; ++x)
      if (plain.row(y)[x] != labelled.row(y)[x]) ++(x < plain.width * 3 / 2 && y < plain.height / 3 ? changed_top_left : changed_elsewhere);
  EXPECT_GT(changed_top_left, 20);
  EXPECT_EQ(changed_elsewhere, 0);
}

TEST(SceneDecor, GridSpacingIsARoundNumberNearAThirdOfTheSmallerHalfSize) {
  EXPECT_DOUBLE_EQ(grid_spacing(400, 60), 20.0);
  EXPECT_DOUBLE_EQ(grid_spacing(217.5, 217.5), 50.0);
  EXPECT_DOUBLE_EQ(grid_spacing(10, 10), 2.0);
  EXPECT_DOUBLE_EQ(grid_spacing(3, 30), 1.0);
}

TEST_F(RenderTest, FloorGridAndPathAreDrawnOnlyWhenAsked) {
  RenderSettings plain_settings = small();
  plain_settings.floor_grid = false;
  OffscreenRenderer plain(model_.get(), plain_settings);
  OffscreenRenderer gridded(model_.get(), small());
  SceneCamera camera(model_.get(), fixed());
  RgbImage without, with, with_path;
  place(0, 0);
  plain.render(model_.get(), data_.get(), camera, "", without);
  gridded.render(model_.get(), data_.get(), camera, "", with);
  int darker_floor = 0;  // the bottom third shows only floor
  for (int y = 2 * with.height / 3; y < with.height; ++y)
    for (int x = 0; x < with.width * 3; ++x) darker_floor += with.row(y)[x] + 20 < without.row(y)[x];
  EXPECT_GT(darker_floor, 100) << "grid lines are drawn darker than the floor";
  const std::vector<WorldPoint> path = {{-3, -1, 0.05}, {3, -1, 0.05}};
  plain.render(model_.get(), data_.get(), camera, "", with_path, path, 0.05);
  int orange = 0;
  for (int y = 0; y < with_path.height; ++y)
    for (int x = 0; x < with_path.width; ++x) {
      const std::uint8_t* p = with_path.row(y) + x * 3;
      orange += p[0] > 150 && p[1] > 50 && p[1] < 150 && p[2] < 80;
    }
  EXPECT_GT(orange, 40);
}

// The shipped insect with its first foot planted through the episode's private model: the
// scene draws that foot dark and leaves the others in their own colour.
TEST(SceneDecor, PlantedFeetAreDrawnDarkFromTheShownModelsPins) {
  const ModelPtr shown = load_model("insect.xml");
  const DataPtr data = make_data(shown.get());
  mj_forward(shown.get(), data.get());
  const int pin = mj_name2id(shown.get(), mjOBJ_EQUALITY, "pin_L1");
  const int planted = mj_name2id(shown.get(), mjOBJ_GEOM, "foot_L1");
  const int lifted = mj_name2id(shown.get(), mjOBJ_GEOM, "foot_R1");
  ASSERT_GE(pin, 0);
  shown->eq_active[pin] = 1;
  mjvScene scene;
  mjv_defaultScene(&scene);
  mjv_makeScene(shown.get(), &scene, 1000);
  mjvOption options;
  mjv_defaultOption(&options);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  mjv_updateScene(shown.get(), data.get(), &options, nullptr, &camera, mjCAT_ALL, &scene);
  PlantedFeet(shown.get()).colour(shown.get(), &scene);
  int seen = 0;
  for (int g = 0; g < scene.ngeom; ++g) {
    const mjvGeom& geom = scene.geoms[g];
    if (geom.objtype != mjOBJ_GEOM) continue;
    if (geom.objid == planted) EXPECT_LT(geom.rgba[0] + geom.rgba[1] + geom.rgba[2], 0.5f) << "planted foot";
    if (geom.objid == lifted)
      EXPECT_FLOAT_EQ(geom.rgba[0], shown->geom_rgba[4 * lifted]) << "a foot in the air keeps its colour";
    seen += geom.objid == planted || geom.objid == lifted;
  }
  EXPECT_EQ(seen, 2);
  mjv_freeScene(&scene);
}

TEST(PngFile, RoundTripsPixelsExactly) {
  RgbImage image(7, 5);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<std::uint8_t>(i * 37 % 256);
  const testing::ScratchFolder scratch;
  const auto path = scratch / "evodyn_png_roundtrip.png";
  write_png(path, image);
  const RgbImage back = read_png(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(PngFile, NonPngIsAnErrorNamingTheFile) {
  const testing::ScratchFolder scratch;
  const auto path = scratch / "evodyn_not_a.png";
  { std::FILE* f = std::fopen(path.c_str(), "w"); std::fputs("hello", f); std::fclose(f); }
  try {
    read_png(path);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("evodyn_not_a.png"), std::string::npos);
  }
}

TEST(Image, ShrinkAveragesBlocksAndSideBySideLaysFramesOut) {
  RgbImage image(4, 2);
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 2; ++y) image.row(y)[x * 3] = static_cast<std::uint8_t>(x < 2 ? 10 * (x + y) : 200);
  const RgbImage half = shrink(image, 2);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 1);
  EXPECT_EQ(half.row(0)[0], 10);  // (0 + 10 + 10 + 20) / 4
  EXPECT_EQ(half.row(0)[3], 200);
  const RgbImage strip = side_by_side({half, half, half}, 1, 255);
  EXPECT_EQ(strip.width, 3 * 2 + 2);
  EXPECT_EQ(strip.row(0)[2 * 3], 255);  // the first gap
  EXPECT_EQ(strip.row(0)[3 * 3], 10);   // the second frame's first pixel
}

// A scripted task: the fixture's box slides along +x at 1 unit per time unit
// for 2 time units, in steps of 0.1.
class SlidingBoxTask : public TaskModel {
 public:
  SlidingBoxTask() : model_(load_model_from_string(kScene, "render fixture")) {}
  const std::vector<ParamSpec>& parameters() const override { return params_; }
  double worst_error() const override { return 1.0; }
  std::unique_ptr<Episode> start_episode() const override { return std::make_unique<Slide>(model_.get()); }

 private:
  class Slide final : public Episode {
   public:
    explicit Slide(const mjModel* model) : model_(model), data_(make_data(model)) {}
    double evaluate(std::span<const double>, Rng&) override { return 0.0; }
    void play(std::span<const double>, Rng&, int, StepObserver& observer) override {
      mj_resetData(model_, data_.get());
      for (int step = 0; step <= 20; ++step) {
        data_->qpos[0] = -1.0 + 0.1 * step;
        mj_forward(model_, data_.get());
        observer.on_step(model_, data_.get(), 0.1 * step);
      }
    }

   private:
    const mjModel* model_;
    DataPtr data_;
  };
  ModelPtr model_;
  std::vector<ParamSpec> params_;
};

TEST(RenderEpisode, WritesEveryFrameTheStripAndTheVideo) {
  const testing::ScratchFolder scratch;
  const auto out = scratch / "film";
  SlidingBoxTask task;
  RenderSettings render;
  render.width = 96;
  render.height = 64;
  CameraSettings camera;
  camera.track = "world";
  camera.distance = 6.0;
  camera.elevation = -20.0;
  FilmSettings film;
  film.fps = 20.0;   // 0.05 time units per frame: every control step shows twice
  film.frames_every = 4;
  film.filmstrip_frames = 3;
  film.time_label = false;
  const FilmSummary summary = render_episode(task, {}, 1, 0, render, camera, film, out);

  EXPECT_EQ(summary.frames, 41);  // 2 time units at 20 frames per unit, both ends included
  EXPECT_NEAR(summary.filmed_time, 2.0, 1e-9);
  EXPECT_EQ(summary.png_frames, 11);  // frames 0, 4, ..., 40
  EXPECT_TRUE(std::filesystem::exists(out / "frames" / "frame_00040.png"));
  EXPECT_FALSE(std::filesystem::exists(out / "frames" / "frame_00001.png"));
  const double first_x = red_centroid(read_png(out / "frames" / "frame_00000.png")).x;
  const double last_x = red_centroid(read_png(out / "frames" / "frame_00040.png")).x;
  EXPECT_GT(last_x, first_x + 20) << "the box slides +x, to the right of a fixed camera";

  ASSERT_TRUE(summary.filmstrip);
  const RgbImage strip = read_png(*summary.filmstrip);
  EXPECT_EQ(strip.width, 3 * 48 + 2 * 4);
  EXPECT_EQ(strip.height, 32);

  if (!find_ffmpeg()) {
    EXPECT_FALSE(summary.video);
    EXPECT_FALSE(summary.video_skipped.empty());
  } else {
    ASSERT_TRUE(summary.video);
    EXPECT_GT(std::filesystem::file_size(*summary.video), 1000u);
    EXPECT_FALSE(std::filesystem::exists(out / "video.mp4.tmp.mp4"));
  }
}

TEST(RenderEpisode, DurationShortensTheFilm) {
  const testing::ScratchFolder scratch;
  const auto out = scratch / "film";
  SlidingBoxTask task;
  RenderSettings render;
  render.width = 64;
  render.height = 48;
  FilmSettings film;
  film.fps = 10.0;
  film.duration = 0.5;
  film.video = false;
  film.frames_every = 0;
  const FilmSummary summary = render_episode(task, {}, 1, 0, render, CameraSettings{}, film, out);
  EXPECT_EQ(summary.frames, 6);
  EXPECT_EQ(summary.png_frames, 0);
  EXPECT_FALSE(summary.video);
}

}  // namespace
}  // namespace evodyn
