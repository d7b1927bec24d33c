// A run keeps a fingerprint of the files its task reads and refuses to resume once they
// changed; the fingerprint follows what reaches the simulation, not the file's text.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "evodyn/eval/task.hpp"
#include "support/experiments.hpp"
#include "support/noisy_sphere_task.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

namespace fs = std::filesystem;

const fs::path kShippedLeg = fs::path(EVODYN_SOURCE_DIR) / "mjcf" / "leg.xml";
constexpr const char* kDecay = R"(<joint name="torso_x" type="slide" axis="1 0 0" damping="0.1"/>)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

class RunFingerprint : public ::testing::Test {
 protected:
  void SetUp() override {
    shipped_ = read_file(kShippedLeg);
  }

  fs::path body(const std::string& name, const std::string& text) {
    write_file_atomically(dir_ / name, text);
    return dir_ / name;
  }

  static Config leg_on(const fs::path& model) {
    Config c = evodyn::testing::defaults("leg");
    c.set("task.model", model.string());
    c.set_from_string("task.duration=10");
    c.set_from_string("ga.population_size=10");
    c.set_from_string("ga.total_trials=60");
    c.set_from_string("run.rescore_draws=2");
    c.set_from_string("run.final_candidates=2");
    c.set_from_string("run.selection_draws=2");
    return c;
  }

  static std::string fingerprint_of(const fs::path& model) { return evodyn::testing::make_task(leg_on(model))->fingerprint(); }

  testing::ScratchFolder scratch_;
  const fs::path& dir_ = scratch_.path();
  std::string shipped_;
};

TEST_F(RunFingerprint, FollowsTheSimulationNotTheFileText) {
  const std::string shipped = fingerprint_of(kShippedLeg);
  EXPECT_EQ(shipped.size(), 16u);
  EXPECT_EQ(fingerprint_of(kShippedLeg), shipped) << "two loads of one file";
  const std::string commented = replaced(shipped_, kDecay, std::string("<!-- a note -->\n\n      ") + kDecay);
  EXPECT_EQ(fingerprint_of(body("commented.xml", commented)), shipped);
  const std::string decayed = replaced(shipped_, R"(axis="1 0 0" damping="0.1")", R"(axis="1 0 0" damping="0.2")");
  EXPECT_NE(fingerprint_of(body("decayed.xml", decayed)), shipped);
  EXPECT_EQ(evodyn::testing::make_task(evodyn::testing::defaults("noisy_sphere"))->fingerprint(), "") << "a task without files";
}

TEST_F(RunFingerprint, ResumingOnAnEditedBodyIsRefusedWithOneLine) {
  const fs::path model = body("leg.xml", shipped_);
  const fs::path run = dir_ / "run";
  RunOptions pause{1};
  pause.pause_after_generations = 1;
  EXPECT_FALSE(start_run(leg_on(model), run, testing::test_tasks(), pause).finished);
  const auto checkpoint = nlohmann::json::parse(read_file(run / "checkpoint.json"));
  EXPECT_EQ(checkpoint.at("fingerprint"), fingerprint_of(model));

  body("leg.xml", replaced(shipped_, R"(axis="1 0 0" damping="0.1")", R"(axis="1 0 0" damping="0.2")"));
  try {
    resume_run(run, testing::test_tasks(), RunOptions{1});
    ADD_FAILURE() << "resumed on an edited body";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((run / "checkpoint.json").string()), std::string::npos) << message;
    EXPECT_NE(message.find("task.model = " + model.string()), std::string::npos) << message;
    EXPECT_NE(message.find("changed"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }

  body("leg.xml", shipped_);
  EXPECT_TRUE(resume_run(run, testing::test_tasks(), RunOptions{1}).finished) << "the restored body resumes";
}

TEST_F(RunFingerprint, CoversAModularWalkersFixedLegController) {
  std::vector<fs::path> legs;
  for (const char* seed : {"1", "2"}) {
    Config c = leg_on(kShippedLeg);
    c.set_from_string(std::string("run.seed=") + seed);
    start_run(c, dir_ / seed, testing::test_tasks(), RunOptions{1});
    legs.push_back(dir_ / seed / "best.json");
  }
  ASSERT_NE(read_file(legs[0]), read_file(legs[1]));
  const auto modular = [](const fs::path& leg) {
    Config c = evodyn::testing::defaults("walker");
    c.set("task.leg_controller", leg.string());
    return evodyn::testing::make_task(c)->fingerprint();
  };
  EXPECT_EQ(modular(legs[0]), modular(legs[0]));
  EXPECT_NE(modular(legs[0]), modular(legs[1]));
  EXPECT_NE(modular(legs[0]), evodyn::testing::make_task(evodyn::testing::defaults("walker"))->fingerprint());
}

}  // namespace
}  // namespace evodyn
