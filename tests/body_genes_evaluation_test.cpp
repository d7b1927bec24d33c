// Evaluating genomes with body genes across threads: the same errors with one thread or two, and a
// genome whose body cannot be built gets the worst error and is counted as diverged.
#include <gtest/gtest.h>

#include "evodyn/eval/evaluator.hpp"
#include "evodyn/tasks/walker/task.hpp"
#include "support/body_gene_configs.hpp"
#include "support/random_params.hpp"

namespace evodyn {
namespace {

// A population in which genomes share bodies, as a converging one does.
std::vector<std::vector<double>> population(const TaskModel& model, std::size_t size) {
  std::vector<std::vector<double>> genomes;
  for (std::size_t i = 0; i < size; ++i) {
    auto params = testing::random_params(model.parameters(), 100 + i);
    if (i % 3 == 1) std::copy(genomes[i - 1].end() - 3, genomes[i - 1].end(), params.end() - 3);
    genomes.push_back(params);
  }
  return genomes;
}

std::vector<std::uint64_t> seeds(std::size_t size) {
  std::vector<std::uint64_t> out;
  for (std::size_t i = 0; i < size; ++i) out.push_back(stream_seed(3, 0, i));
  return out;
}

TEST(BodyGenesEvaluation, OneAndTwoThreadsGiveTheSameErrors) {
  const Config config = testing::walker_with_body_genes();
  const auto one_model = std::make_shared<const WalkerModel>(config, true);
  const auto two_model = std::make_shared<const WalkerModel>(config, true);
  const auto genomes = population(*one_model, 12);
  const BatchResult one = make_evaluator(one_model, 1)->evaluate(genomes, seeds(12));
  const BatchResult two = make_evaluator(two_model, 2)->evaluate(genomes, seeds(12));
  EXPECT_EQ(one.errors, two.errors);
  EXPECT_EQ(one.diverged, 0u);
  EXPECT_EQ(one_model->genome_bodies()->counts().built, 8u) << "4 of the 12 share their predecessor's body";
}

TEST(BodyGenesEvaluation, AGenomeWhoseBodyFailsGetsTheWorstErrorAndIsCounted) {
  const Config config = testing::config_from_toml(
      "[task]\nname = \"walker\"\nduration = 20.0\n[body.genes]\nfoot_mass = [0.001, 1.0]\n", "foot.toml");
  const auto model = std::make_shared<const WalkerModel>(config, true);
  auto genomes = population(*model, 3);
  for (auto& genome : genomes) genome.back() = 0.5;
  // Below MuJoCo's smallest mass a moving body does not compile: no decoded gene reaches it from
  // this range, so the value is set directly, as a body that fails inside a range would be.
  genomes[1].back() = 1e-30;
  const BatchResult result = make_evaluator(model, 2)->evaluate(genomes, seeds(3));
  EXPECT_EQ(result.diverged, 1u);
  EXPECT_EQ(result.errors[1], model->worst_error());
  EXPECT_LT(result.errors[0], model->worst_error());
  WalkerEpisode episode(*model);
  try {
    episode.configure(genomes[1]);
    ADD_FAILURE() << "the body compiled";
  } catch (const EpisodeDiverged& e) {
    EXPECT_EQ(std::string(e.what()).rfind("insect.xml with body genes foot_mass 1e-30: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace evodyn
