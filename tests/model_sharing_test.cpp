// A task's MJCF is compiled once per process: the evaluator's workers, the final choice and
// re-scoring, and the scoring of a saved genome all share one model; reading a genome compiles
// nothing.
#include <gtest/gtest.h>

#include "evodyn/base/read_file.hpp"
#include "evodyn/eval/evaluator.hpp"
#include "evodyn/eval/rescore.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "evodyn/sim/mujoco_model.hpp"
#include "support/experiments.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

// A copy of a shipped body with a comment of its own: bytes no earlier test compiled.
std::string fresh_copy(const std::string& shipped, const testing::ScratchFolder& scratch) {
  const auto path = scratch / shipped;
  const std::string xml = read_file(std::string(EVODYN_SOURCE_DIR) + "/mjcf/" + shipped);
  write_file_atomically(path, "<!-- " + path.string() + " -->\n" + xml);
  return path.string();
}

Config small_run(const std::string& task, const std::string& model) {
  Config c = testing::defaults(task);
  c.set("task.model", model);
  c.set("task.duration", 5.0);
  c.set("ga.population_size", std::int64_t{12});
  c.set("ga.total_trials", std::int64_t{24});
  c.set("run.final_candidates", std::int64_t{3});
  c.set("run.selection_draws", std::int64_t{2});
  c.set("run.rescore_draws", std::int64_t{4});
  return c;
}

class ModelSharing : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ModelSharing, AnEvolutionOnTwoThreadsCompilesItsBodyOnce) {
  const testing::ScratchFolder scratch;
  const auto [task, shipped] = GetParam();
  const Config config = small_run(task, fresh_copy(shipped, scratch));
  const std::size_t before = mjcf_compilations();
  const RunSummary run = start_run(config, scratch / "run", testing::test_tasks(), {.threads = 2});
  ASSERT_TRUE(run.finished);
  EXPECT_EQ(mjcf_compilations() - before, 1u) << "workers, final choice and re-scoring share one compiled body";

  // Scoring the saved genome on two threads, as `evodyn score` does, compiles nothing new.
  const GenomeRecord best = testing::read_genome(scratch / "run" / "best.json");
  EXPECT_EQ(mjcf_compilations() - before, 1u) << "reading a genome checks its size without a model";
  const auto evaluator = make_evaluator(load_task_model(best.config.for_scoring(), testing::test_tasks()), 2);
  rescore(*evaluator, best.parameters, 1, 8);
  EXPECT_EQ(mjcf_compilations() - before, 1u);
}

INSTANTIATE_TEST_SUITE_P(Tasks, ModelSharing,
                         ::testing::Values(std::pair{"chemotaxis", "chemotaxis.xml"}, std::pair{"walker", "insect.xml"}),
                         [](const auto& info) { return std::string(info.param.first); });

TEST(ModelSharing, AnEditedBodyIsCompiledAfresh) {
  const testing::ScratchFolder scratch;
  const std::string path = fresh_copy("leg.xml", scratch);
  const SharedModel first = shared_model(path);
  EXPECT_EQ(shared_model(path), first) << "the same bytes share one model";
  write_file_atomically(path, read_file(path) + "\n<!-- edited -->\n");
  EXPECT_NE(shared_model(path), first) << "an edit between loads is compiled, never served stale";
}

}  // namespace
}  // namespace evodyn
