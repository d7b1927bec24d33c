// A run with body genes resumes only under the declaration it started with: the fingerprint in its
// checkpoint covers the genes, so a checkpoint whose declaration was edited is refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "evodyn/base/error.hpp"
#include "evodyn/base/read_file.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/run/evolution_run.hpp"
#include "support/body_gene_configs.hpp"
#include "support/scratch.hpp"

namespace evodyn {
namespace {

TEST(BodyGenesResume, AnEditedDeclarationIsRefusedAndTheOriginalResumes) {
  const testing::ScratchFolder scratch;
  Config config = testing::walker_with_body_genes();
  config.set_from_string("ga.population_size=10");
  config.set_from_string("ga.total_trials=30");
  config.set_from_string("run.rescore_draws=1");
  config.set_from_string("run.final_candidates=1");
  config.set_from_string("run.selection_draws=1");
  const auto run = scratch / "run";
  RunOptions pause{1};
  pause.pause_after_generations = 1;
  ASSERT_FALSE(start_run(config, run, testing::test_tasks(), pause).finished);

  const std::string original = read_file(run / "checkpoint.json");
  nlohmann::json edited = nlohmann::json::parse(original);
  edited["config"]["body.genes.leg_length"] = {10.0, 25.0};
  write_file_atomically(run / "checkpoint.json", edited.dump());
  try {
    resume_run(run, testing::test_tasks(), RunOptions{1});
    ADD_FAILURE() << "resumed under another declaration";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("changed since it started"), std::string::npos) << e.what();
  }
  write_file_atomically(run / "checkpoint.json", original);
  EXPECT_TRUE(resume_run(run, testing::test_tasks(), RunOptions{1}).finished);
}

}  // namespace
}  // namespace evodyn
