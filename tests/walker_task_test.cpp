// The leg and walker tasks: architecture sizes, other leg counts, sensor conditions, the
// fallen-stance rule, the modular architecture, determinism and the error definition.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/experiments.hpp"
#include "support/genome_files.hpp"
#include "support/random_params.hpp"
#include "support/scratch.hpp"
#include "evodyn/tasks/walker/trace.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/body/insect_generator.hpp"
#include "evodyn/io/genome_file.hpp"
#include "evodyn/eval/task.hpp"
#include "evodyn/tasks/walker/task.hpp"

namespace evodyn {
namespace {

using testing::random_params;

Config short_config(const std::string& task, const std::string& sensors = "on") {
  Config config = evodyn::testing::defaults(task);
  config.set("task.duration", 30.0);
  config.set("task.sensors", sensors);
  return config;
}

double evaluate(const Config& config, std::span<const double> params, std::uint64_t seed) {
  auto task = evodyn::testing::make_task(config);
  Rng rng(seed);
  return task->evaluate(params, rng);
}

std::string generated_body(int legs_per_side, const testing::ScratchFolder& scratch) {
  InsectVariation variation;
  variation.legs_per_side = legs_per_side;
  const std::string path = (scratch / ("insect_" + std::to_string(2 * legs_per_side) + ".xml")).string();
  write_file_atomically(path, generate_insect(read_file(std::string(EVODYN_SOURCE_DIR) + "/mjcf/insect.xml"),
                                              "insect.xml", variation));
  return path;
}

TEST(PlayedTrial, MixedTrialsWalkEachStartWithThenWithoutTheSensor) {
  for (int trial = 0; trial < 6; ++trial) {
    const PlayedTrial mixed = played_trial(SensorCondition::Mixed, trial);
    EXPECT_EQ(mixed.start_index, trial / 2);
    EXPECT_EQ(mixed.sensors, trial % 2 == 0);
    EXPECT_EQ(played_trial(SensorCondition::On, trial).start_index, trial);
    EXPECT_TRUE(played_trial(SensorCondition::On, trial).sensors);
    EXPECT_FALSE(played_trial(SensorCondition::Off, trial).sensors);
  }
}

TEST(WalkerTask, LegControllerHas40ParametersAnd160Bits) {
  const Config config = evodyn::testing::defaults("leg");
  auto task = evodyn::testing::make_task(config);
  EXPECT_EQ(task->parameters().size(), 40u);
  EXPECT_EQ(make_encoding(config, task->parameters()).bit_count(), 160u);
}

TEST(WalkerTask, HexapodHas50ParametersAnd200Bits) {
  const Config config = evodyn::testing::defaults("walker");
  auto task = evodyn::testing::make_task(config);
  EXPECT_EQ(task->parameters().size(), 50u);
  EXPECT_EQ(make_encoding(config, task->parameters()).bit_count(), 200u);
}

// Four and eight legs: the same 50 parameters, found and coupled from the names alone.
TEST(WalkerTask, OtherLegCountsKeepTheArchitectureAndEvaluate) {
  const testing::ScratchFolder scratch;
  for (int per_side : {2, 4}) {
    Config config = short_config("walker");
    config.set("task.model", generated_body(per_side, scratch));
    const WalkerModel model(config, true);
    WalkerEpisode task(model);
    EXPECT_EQ(model.parameters().size(), 50u);
    EXPECT_EQ(task.body().leg_count(), 2 * per_side);
    EXPECT_EQ(model.layout().crossbody.size(), static_cast<std::size_t>(per_side));
    EXPECT_EQ(model.layout().intersegmental.size(), static_cast<std::size_t>(2 * (per_side - 1)));
    const auto params = random_params(model.parameters(), 5);
    Rng rng(9);
    const double error = task.evaluate(params, rng);
    EXPECT_TRUE(std::isfinite(error));
    EXPECT_LE(error, model.worst_error());
    Rng again(9);
    EXPECT_EQ(task.evaluate(params, again), error);
  }
}

TEST(WalkerTask, EvaluationIsDeterministicForASeed) {
  const Config config = short_config("walker");
  auto task = evodyn::testing::make_task(config);
  const auto params = random_params(task->parameters(), 11);
  const double first = evaluate(config, params, 42);
  EXPECT_EQ(evaluate(config, params, 42), first) << "a fresh task instance must give the same error";
  Rng rng(42);
  task->evaluate(random_params(task->parameters(), 12), rng);  // a different genome before must leave no trace
  Rng same(42);
  EXPECT_EQ(task->evaluate(params, same), first);
  EXPECT_NE(evaluate(config, params, 43), first) << "the seed draws the start";
}

// Error = (max_speed * duration - distance)^2 for one trial.
TEST(WalkerTask, ErrorIsSquaredShortfallFromTopSpeed) {
  const Config config = short_config("walker");
  const WalkerModel model(config, true);
  WalkerEpisode task(model);
  const auto params = random_params(model.parameters(), 3);
  Rng rng(8);
  const double error = task.evaluate(params, rng);
  Rng replay(8);
  task.configure(params);
  const double distance = task.run(model.draw_start(replay), true, 30.0);
  const double shortfall = model.max_speed() * 30.0 - distance;
  EXPECT_DOUBLE_EQ(error, shortfall * shortfall);
}

std::vector<double> without_sensor_weights(std::vector<double> params) {
  for (std::size_t i = 35; i < 40; ++i) params[i] = 0.0;
  return params;
}

TEST(WalkerTask, SensorConditionsOffAndMixed) {
  for (const char* kind : {"leg", "walker"}) {
    auto task = evodyn::testing::make_task(short_config(kind));
    const auto params = random_params(task->parameters(), 21);
    const double on = evaluate(short_config(kind, "on"), params, 4);
    const double off = evaluate(short_config(kind, "off"), params, 4);
    // Sensors off is the same as a controller whose sensor weights are zero.
    EXPECT_EQ(off, evaluate(short_config(kind, "on"), without_sensor_weights(params), 4)) << kind;
    // Mixed walks each start with and without the sensor and averages.
    EXPECT_DOUBLE_EQ(evaluate(short_config(kind, "mixed"), params, 4), 0.5 * (on + off)) << kind;
  }
}

// The scale multiplies the angle before the weights: scale 4 with weights w is scale 1 with 4w
// (powers of two, so both products are exact), and it changes what the sensor does.
TEST(WalkerTask, AngleInputScaleMultipliesTheSensorReading) {
  for (const char* kind : {"leg", "walker"}) {
    auto task = evodyn::testing::make_task(short_config(kind));
    const double standing = 180.0 * 180.0;  // (max_speed x duration)^2: no step taken
    std::vector<double> params;
    for (std::uint64_t seed = 1; seed < 200 && params.empty(); ++seed) {
      params = random_params(task->parameters(), seed);
      if (evaluate(short_config(kind), params, 5) == standing) params.clear();
    }
    ASSERT_FALSE(params.empty()) << kind << ": no random controller moves";
    for (std::size_t i = 35; i < 40; ++i) params[i] *= 0.25;
    Config scaled = short_config(kind);
    scaled.set("task.angle_input_scale", 4.0);
    auto stronger = params;
    for (std::size_t i = 35; i < 40; ++i) stronger[i] *= 4.0;
    const double with_scale = evaluate(scaled, params, 5);
    EXPECT_EQ(with_scale, evaluate(short_config(kind), stronger, 5)) << kind;
    EXPECT_NE(with_scale, evaluate(short_config(kind), params, 5)) << kind;
  }
}

// Random controllers fall; with sliding feet some of their falls play out otherwise, and the run
// is another experiment (fingerprint). Holding feet, the default, leave the fingerprint as it was.
TEST(WalkerTask, FallenStanceSlideChangesTheWalksThatFall) {
  const Config hold = short_config("walker");
  Config slide = hold;
  slide.set("task.fallen_stance", std::string("slide"));
  const auto task = evodyn::testing::make_task(hold);  // owns the specs
  int changed = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto params = random_params(task->parameters(), seed);
    changed += evaluate(slide, params, 5) != evaluate(hold, params, 5);
  }
  EXPECT_GT(changed, 0);
  Config named_hold = hold;
  named_hold.set("task.fallen_stance", std::string("hold"));
  EXPECT_EQ(WalkerModel(named_hold, true).fingerprint(), WalkerModel(hold, true).fingerprint());
  EXPECT_NE(WalkerModel(slide, true).fingerprint(), WalkerModel(hold, true).fingerprint());
}

TEST(WalkerTask, FallenStanceNamesItsValues) {
  try {
    testing::config_from_toml("[task]\nname = \"walker\"\nfallen_stance = \"slip\"\n", "x.toml");
    FAIL() << "fallen_stance = \"slip\" was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "x.toml: task.fallen_stance: 'slip' is not one of: hold, slide");
  }
}

TEST(WalkerTask, LesionRemovesTheSensor) {
  const Config config = short_config("walker");
  auto task = evodyn::testing::make_task(config);
  const auto params = random_params(task->parameters(), 31);
  Rng a(6), b(6);
  const WalkerModel model(config, true);
  const WalkTrace lesioned = trace_walk(model, params, a, true, 0.0);
  const WalkTrace zeroed = trace_walk(model, without_sensor_weights(params), b, false, 0.0);
  EXPECT_FALSE(lesioned.sensors);
  EXPECT_EQ(lesioned.gait.body_x, zeroed.gait.body_x);
  EXPECT_EQ(lesioned.gait.time.size(), 301u);
  EXPECT_EQ(lesioned.gait.legs.size(), 6u);
  EXPECT_EQ(lesioned.neuron_names.size(), 30u);
}

// Modular: a fixed leg controller on every leg, evolving only the couplings, is the
// full architecture with those leg parameters.
TEST(WalkerTask, ModularEvolvesOnlyTheCouplings) {
  const testing::ScratchFolder scratch;
  const std::vector<double> leg = random_params(leg_controller_parameters(), 41);
  const std::string path = testing::write_genome_file(scratch / "leg_best.json", testing::defaults("leg"), leg, Bits(160, 0));

  Config modular = short_config("walker");
  modular.set("task.leg_controller", path);
  auto task = evodyn::testing::make_task(modular);
  ASSERT_EQ(task->parameters().size(), 10u);
  EXPECT_EQ(make_encoding(modular, task->parameters()).bit_count(), 40u);
  const auto coupling = random_params(task->parameters(), 42);
  std::vector<double> full = leg;
  full.insert(full.end(), coupling.begin(), coupling.end());
  EXPECT_EQ(evaluate(modular, coupling, 7), evaluate(short_config("walker"), full, 7));

  Config wrong = short_config("walker");
  const std::string walker_path =
      testing::write_genome_file(scratch / "walker_best.json", testing::defaults("walker"), full, Bits(200, 0));
  wrong.set("task.leg_controller", walker_path);
  try {
    evodyn::testing::make_task(wrong);
    FAIL() << "a walker genome was accepted as a leg controller";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("task.leg_controller"), std::string::npos) << e.what();
  }
}

// A leg controller file that is not JSON, or holds a number past a double's range (nlohmann
// throws out_of_range there, not parse_error): one Error naming the key and the file.
TEST(WalkerTask, AnUnreadableLegControllerIsOneErrorNamingTheKeyAndTheFile) {
  const testing::ScratchFolder scratch;
  for (const std::string text : {std::string("{\"parameters\": [1e999]}"), std::string("{\"parameters\": ["),
                                 std::string("")}) {
    const std::string path = (scratch / "leg_best.json").string();
    std::ofstream(path) << text;
    Config modular = short_config("walker");
    modular.set("task.leg_controller", path);
    try {
      evodyn::testing::make_task(modular);
      FAIL() << "accepted a leg controller file holding: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("task.leg_controller: " + path + ": not valid JSON", 0), 0u) << e.what();
    }
  }
}

struct CountingObserver : StepObserver {
  int steps = 0;
  void on_step(const mjModel_*, const mjData_*, double) override { ++steps; }
};

TEST(WalkerTask, PlayShowsEveryStep) {
  const Config config = short_config("leg");
  auto task = evodyn::testing::make_task(config);
  CountingObserver observer;
  Rng rng(1);
  task->play(random_params(task->parameters(), 2), rng, 0, observer);
  EXPECT_EQ(observer.steps, 301);
}

}  // namespace
}  // namespace evodyn
