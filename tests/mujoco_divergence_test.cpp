// A genome that blows up a real MuJoCo simulation gets the worst error, is counted
// in the run log, and the run goes on; MuJoCo's own error path never exits or writes
// MUJOCO_LOG.TXT.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/config/config.hpp"
#include "evodyn/base/error.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "evodyn/base/rng.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "evodyn/eval/task.hpp"
#include "support/experiments.hpp"
#include "support/scratch.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kSource(EVODYN_SOURCE_DIR);

// The chemotaxis world with motors 2e14 times stronger: any motor output pushes the
// 0.001-mass agent with accelerations past MuJoCo's 1e10 limit (bad qacc).
std::string overpowered_chemotaxis_world() {
  std::string xml = evodyn::read_file(kSource / "mjcf" / "chemotaxis.xml");
  const std::string normal = "gear=\"5 0 0 0 0 0\"";
  int replaced = 0;
  for (auto at = xml.find(normal); at != std::string::npos; at = xml.find(normal, at), ++replaced)
    xml.replace(at, normal.size(), "gear=\"1e15 0 0 0 0 0\"");
  EXPECT_EQ(replaced, 2) << "mjcf/chemotaxis.xml changed: update this test's motor edit";
  return xml;
}

class MujocoDivergence : public ::testing::Test {
 protected:
  void SetUp() override {
    evodyn::write_file_atomically(root_ / "overpowered.xml", overpowered_chemotaxis_world());
    // MuJoCo's default handlers would drop MUJOCO_LOG.TXT into the working folder.
    previous_dir_ = fs::current_path();
    fs::current_path(root_);
  }
  void TearDown() override {
    EXPECT_FALSE(fs::exists(root_ / "MUJOCO_LOG.TXT"));
    fs::current_path(previous_dir_);
  }

  evodyn::Config config() const {
    evodyn::Config c = evodyn::testing::load_config((kSource / "configs" / "chemotaxis.toml").string());
    c.set("task.model", (root_ / "overpowered.xml").string());
    c.set("task.duration", 5.0);
    return c;
  }

  // Every neuron unconnected, time constants 1, all thresholds `threshold`: the motor
  // outputs settle at sigmoid(threshold).
  static std::vector<double> uniform_controller(const evodyn::testing::TestTask& task, double threshold) {
    std::vector<double> params;
    for (const auto& spec : task.parameters())
      params.push_back(spec.kind == evodyn::ParamKind::TimeConstant ? 1.0
                       : spec.kind == evodyn::ParamKind::Threshold  ? threshold
                                                                    : 0.0);
    return params;
  }

  evodyn::testing::ScratchFolder scratch_;
  const fs::path& root_ = scratch_.path();
  fs::path previous_dir_;
};

TEST_F(MujocoDivergence, ABlownUpGenomeGetsTheWorstErrorAndIsCounted) {
  const evodyn::Config overpowered = config();
  evodyn::Config normal = overpowered;
  normal.set("task.model", std::string("chemotaxis.xml"));
  const auto task = evodyn::testing::make_task(overpowered);
  const std::vector<std::vector<double>> params(3, uniform_controller(*task, 4.0));
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
  const std::size_t warnings_before = evodyn::mujoco_warning_count();
  for (int threads : {1, 2}) {
    const auto blown = evodyn::make_evaluator(task->shared_model(), threads)->evaluate(params, seeds);
    EXPECT_EQ(blown.diverged, 3u) << threads << " threads";
    for (double f : blown.errors) EXPECT_EQ(f, task->worst_error());
    const auto calm = evodyn::make_evaluator(evodyn::testing::make_task(normal)->shared_model(), threads)->evaluate(params, seeds);
    EXPECT_EQ(calm.diverged, 0u) << "the same controllers on the shipped body";
  }
  EXPECT_GT(evodyn::mujoco_warning_count(), warnings_before) << "MuJoCo's bad-qacc warning reaches the counter";
}

TEST_F(MujocoDivergence, ARunWithDivergingGenomesCompletesAndLogsThem) {
  evodyn::Config c = config();
  c.set("ga.total_trials", std::int64_t{60});
  c.set("ga.population_size", std::int64_t{20});
  c.set("ga.report_interval", std::int64_t{20});  // a report every generation: the budget is met exactly
  c.set("run.rescore_draws", std::int64_t{2});
  const evodyn::RunSummary s = evodyn::start_run(c, root_ / "run", evodyn::testing::test_tasks(), {.threads = 2});
  EXPECT_TRUE(s.finished);
  EXPECT_EQ(s.trials, 60);

  std::istringstream log(evodyn::read_file(root_ / "run" / "log.csv"));
  std::string header;
  std::getline(log, header);
  ASSERT_EQ(header.substr(header.rfind(",diverged,") + 1), "diverged,seconds");
  std::int64_t diverged = 0;
  int rows = 0;
  for (std::string line; std::getline(log, line); ++rows) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    diverged += std::stoll(fields[fields.size() - 2]);
  }
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(diverged, 60) << "every controller blows this body up";
  EXPECT_EQ(s.selected_error, evodyn::testing::make_task(c)->worst_error());
}

// An error inside MuJoCo (here: its stack overflows while stepping) becomes an
// evodyn::Error instead of "Press Enter to exit" and exit().
TEST_F(MujocoDivergence, AnErrorInsideMujocoBecomesAnExceptionNotAnExit) {
  const std::string xml = R"(<mujoco><size nstack="50"/><worldbody>
      <body><freejoint/><geom type="box" size="1 1 1"/></body>
      <body pos="0.5 0 0"><freejoint/><geom type="box" size="1 1 1"/></body>
    </worldbody></mujoco>)";
  EXPECT_THROW(
      {
        const evodyn::ModelPtr model = evodyn::load_model_from_string(xml, "tiny_stack.xml");
        const evodyn::DataPtr data = evodyn::make_data(model.get());
        for (int i = 0; i < 10; ++i) mj_step(model.get(), data.get());
      },
      evodyn::Error);
}

}  // namespace
