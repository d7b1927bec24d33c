// The 3-D insect and the walker3d task: the body loads by its naming convention, stands on its
// feet, falls on its belly without them, walks a scripted tripod; the task has the planar
// walker's 50 parameters, scores alike on one and two threads, and plays a planar genome.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "evodyn/analysis/gait_walks.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/tasks/walker/varied_insect.hpp"
#include "evodyn/tasks/walker3d/task.hpp"
#include "evodyn/tasks/walker3d/trace.hpp"
#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/random_params.hpp"
#include "support/scratch.hpp"
#include "support/scripted_tripod.hpp"

namespace evodyn {
namespace {

std::shared_ptr<const Walker3dModel> load_model(const Config& config) {
  return std::dynamic_pointer_cast<const Walker3dModel>(load_task_model(config, testing::test_tasks()));
}

std::shared_ptr<const Walker3dModel> default_model() { return load_model(testing::defaults("walker3d")); }

// The body walked for `duration` with every foot held `down` (true) or lifted (false).
Walk3dRecord hold_feet(const Walker3dModel& model, bool down, double duration) {
  Insect3dBody body(model.body_model(), model.layout(), model.settings().control_step,
                    model.settings().min_double_stance);
  body.reset(std::vector<double>(body.leg_count(), 0.0), model.settings().settle);
  for (int leg = 0; leg < body.leg_count(); ++leg) body.set_foot(leg, down);
  for (long k = 0; k < std::lround(duration / body.dt()); ++k) body.step();
  return body.record();
}

TEST(Walker3dBody, LoadsSixLegsWithHipLiftAndStretchJoints) {
  const auto model = default_model();
  const Insect3dLayout& layout = model->layout();
  EXPECT_EQ(layout.labels(), (std::vector<std::string>{"L1", "L2", "L3", "R1", "R2", "R3"}));
  const mjModel* m = model->body_model();
  for (const std::string& label : layout.labels()) {
    for (const std::string& joint : {"hip_" + label, "lift_" + label, "stretch_" + label})
      EXPECT_GE(mj_name2id(m, mjOBJ_JOINT, joint.c_str()), 0) << joint;
  }
  for (const Leg3dLayout& leg : layout.legs) {
    EXPECT_NEAR(leg.angle_max, std::numbers::pi / 6, 1e-9);
    EXPECT_NEAR(leg.angle_min, -std::numbers::pi / 6, 1e-9);
    EXPECT_GE(leg.stretch_qpos, 0);
  }
  EXPECT_EQ(layout.neighbours.crossbody.size(), 3u);
  EXPECT_EQ(layout.neighbours.intersegmental.size(), 4u);
  EXPECT_EQ(m->opt.gravity[2], -5.0);
}

TEST(Walker3dBody, MissingLiftJointIsOneLineNamingIt) {
  const testing::ScratchFolder scratch;
  std::string xml = read_file(std::string(EVODYN_SOURCE_DIR) + "/mjcf/insect3d.xml");
  for (const std::string& from : {std::string("joint name=\"lift_L2\""), std::string("joint=\"lift_L2\"")}) {
    const auto at = xml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), from.substr(0, from.find("lift_L2")) + "raise_L2\"");
  }
  const std::string path = (scratch.path() / "insect3d.xml").string();
  write_file_atomically(path, xml);
  Config config = testing::defaults("walker3d");
  config.set("task.model", path);
  try {
    load_model(config);
    FAIL() << "loaded a body without lift_L2";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("missing joint 'lift_L2'"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(Walker3dBody, EvodynBodyVariesItAndTheVariantWalksAsWalker3d) {
  const testing::ScratchFolder scratch;
  const InsectVariation variation{.legs_per_side = 2, .leg_length = 18.0, .hip_range = 0.6};
  const VariedInsect insect = make_varied_insect("insect3d.xml", variation, "varied.xml");
  EXPECT_EQ(insect.legs, (std::vector<std::string>{"L1", "L2", "R1", "R2"}));
  write_file_atomically(scratch / "varied.xml", insect.xml);
  Config config = testing::defaults("walker3d");
  config.set("task.model", (scratch / "varied.xml").string());
  const auto model = load_model(config);
  const mjModel* m = model->body_model();
  for (const Leg3dLayout& leg : model->layout().legs) {
    EXPECT_NEAR(leg.angle_max, 0.6, 1e-12);
    // The foot sits a leg's length from its hip, and still lifts and stretches.
    EXPECT_NEAR(std::abs(m->body_pos[3 * m->geom_bodyid[leg.foot_geom] + 1]), 18.0, 1e-12);
    EXPECT_GE(leg.lift, 0);
    EXPECT_GE(leg.stretch_qpos, 0);
  }
  EXPECT_EQ(hold_feet(*model, true, 5.0).falls, 0);  // it stands on its four feet
  try {
    make_varied_insect("insect3d.xml", {.velocity_decay = 1.0}, "varied.xml");
    FAIL() << "a velocity decay was put on a free torso";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no joint named torso_x"), std::string::npos) << e.what();
  }
}

TEST(Walker3dBody, StandsOnFeetItNeverLifts) {
  const Walk3dRecord walk = hold_feet(*default_model(), true, 30.0);
  EXPECT_EQ(walk.falls, 0);
  EXPECT_LT(std::abs(walk.distance), 0.1);
  EXPECT_LT(walk.max_pitch, 0.01);
  EXPECT_LT(walk.max_roll, 0.01);
}

TEST(Walker3dBody, CountsMuJoCoWarningsOfAWalkWithoutPrintingThem) {
  EXPECT_EQ(hold_feet(*default_model(), true, 5.0).mujoco_warnings, 0);
  // Room for two contacts: six feet on the floor fill the contact buffer at every step.
  const testing::ScratchFolder scratch;
  std::string xml = read_file(std::string(EVODYN_SOURCE_DIR) + "/mjcf/insect3d.xml");
  const std::string size = "<size njmax=\"100\" nconmax=\"20\"/>";
  ASSERT_NE(xml.find(size), std::string::npos);
  xml.replace(xml.find(size), size.size(), "<size njmax=\"100\" nconmax=\"2\"/>");
  write_file_atomically(scratch / "cramped.xml", xml);
  Config config = testing::defaults("walker3d");
  config.set("task.model", (scratch / "cramped.xml").string());
  EXPECT_GT(hold_feet(*load_model(config), true, 5.0).mujoco_warnings, 0);
}

TEST(Walker3dBody, FallsOnItsBellyWhenEveryFootLifts) {
  const Walk3dRecord walk = hold_feet(*default_model(), false, 30.0);
  EXPECT_GE(walk.falls, 1);
  EXPECT_GT(walk.fallen_time, 20.0);
}

TEST(Walker3dBody, ScriptedTripodWalksForward) {
  const auto model = default_model();
  Insect3dBody body(model->body_model(), model->layout(), 0.1, model->settings().min_double_stance);
  body.reset(std::vector<double>(body.leg_count(), 0.0), model->settings().settle);
  for (int k = 0; k < 600; ++k) testing::step_scripted_tripod(body, 6.0);
  const Walk3dRecord walk = body.record();
  EXPECT_GT(walk.distance, 30.0);
  EXPECT_EQ(walk.falls, 0);
  EXPECT_LT(walk.max_roll, 0.1);
  EXPECT_GT(walk.slip, 0.0);
}

TEST(Walker3dTask, HasTheWalkersFiftyParametersAndTwoHundredBits) {
  const Config config = testing::defaults("walker3d");
  const auto model = load_model(config);
  EXPECT_EQ(model->parameters().size(), 50u);
  EXPECT_EQ(make_encoding(config, model->parameters()).bit_count(), 200u);
  const auto planar = load_task_model(testing::defaults("walker"), testing::test_tasks());
  for (std::size_t i = 0; i < 50; ++i) EXPECT_EQ(model->parameters()[i].name, planar->parameters()[i].name);
}

TEST(Walker3dTask, OneAndTwoThreadsGiveIdenticalErrors) {
  Config config = testing::defaults("walker3d");
  config.set("task.duration", 10.0);
  const auto model = load_model(config);
  std::vector<std::vector<double>> genomes;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t k = 0; k < 4; ++k) {
    genomes.push_back(testing::random_params(model->parameters(), 100 + k));
    seeds.push_back(7 + k);
  }
  const BatchResult one = make_evaluator(model, 1)->evaluate(genomes, seeds);
  const BatchResult two = make_evaluator(model, 2)->evaluate(genomes, seeds);
  ASSERT_EQ(one.errors.size(), 4u);
  EXPECT_EQ(one.errors, two.errors);
  EXPECT_EQ(one.diverged, 0u);
}

TEST(Walker3dTask, RecordsEveryWalkOfAnEvaluation) {
  Config config = testing::defaults("walker3d");
  config.set("task.duration", 5.0);
  config.set("task.trials", std::int64_t{2});
  config.set("task.sensors", std::string("mixed"));
  const auto model = load_model(config);
  auto episode = model->start_episode();
  Rng rng(3);
  const double error = episode->evaluate(testing::random_params(model->parameters(), 1), rng);
  const auto& walks = dynamic_cast<Walker3dEpisode&>(*episode).records();
  ASSERT_EQ(walks.size(), 4u);
  double mean = 0;
  for (const auto& walk : walks) mean += model->error_of(walk.distance) / 4;
  EXPECT_DOUBLE_EQ(error, mean);
}

TEST(Walker3dTask, PlaysAPlanarWalkerGenomeUnchanged) {
  const testing::ScratchFolder scratch;
  Config planar = testing::defaults("walker");
  planar.set("task.duration", 5.0);
  planar.set("task.trials", std::int64_t{2});
  const GenomeRecord genome = testing::random_genome(planar, 11);
  const auto path = testing::write_genome_file(scratch.path() / "best.json", genome);
  const GenomeRecord moved =
      genome_for_task(testing::read_genome(path), "walker3d", path.string(), testing::test_tasks());
  EXPECT_EQ(moved.config.task_name(), "walker3d");
  EXPECT_EQ(moved.config.get_string("task.model"), "insect3d.xml");
  EXPECT_EQ(moved.config.get_double("task.duration"), 5.0);
  EXPECT_EQ(moved.config.get_int("task.trials"), 2);
  EXPECT_EQ(moved.parameters, genome.parameters);
  const auto model = load_model(moved.config);
  Rng rng(5);
  const double error = model->start_episode()->evaluate(moved.parameters, rng);
  EXPECT_TRUE(std::isfinite(error));
  EXPECT_LE(error, model->worst_error());
}

TEST(Walker3dGait, AnalyzesTheWalkTheReplayPlaysWithTheBellyAsTheFall) {
  Config planar = testing::defaults("walker");
  planar.set("task.duration", 20.0);
  const testing::ScratchFolder scratch;
  const auto path = testing::write_genome_file(scratch / "best.json", testing::random_genome(planar, 11));
  const GenomeRecord genome =
      genome_for_task(testing::read_genome(path), "walker3d", path.string(), testing::test_tasks());
  const GaitWalks walks(genome, path.string(), {.seed = 4});
  const GaitWalk walk = walks.walk(2);

  Rng rng(stream_seed(4, 0, 2));  // a replay's walk 2 with --seed 4
  const Walk3dTrace trace = trace_walk3d(*load_model(genome.config), genome.parameters, rng, false, 20.0);
  EXPECT_EQ(walk.distance, trace.record.distance);
  EXPECT_EQ(walk.gait.foot_down, trace.gait.foot_down);
  ASSERT_EQ(walk.gait.legs.size(), 6u);
  const GaitSummary summary = walks.analyze(walk);
  ASSERT_TRUE(summary.stable_fraction.has_value());  // the belly off the floor
  ASSERT_TRUE(summary.tripod.has_value());
}

TEST(Walker3dTask, GenomeOfAnotherArchitectureIsOneLineNamingTheCounts) {
  const testing::ScratchFolder scratch;
  const GenomeRecord leg = testing::random_genome(testing::defaults("leg"), 3);
  const auto path = testing::write_genome_file(scratch.path() / "best.json", leg);
  try {
    genome_for_task(testing::read_genome(path), "walker3d", path.string(), testing::test_tasks());
    FAIL() << "a 40-parameter genome was taken";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("genome has 40 parameters, task 'walker3d' needs 50"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace evodyn
