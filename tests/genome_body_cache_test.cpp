// A genome with body genes walks its own body, built from the task's MJCF and cached by the gene
// values: a cached body scores exactly as a freshly compiled one, and the genes change the walk.
#include <gtest/gtest.h>

#include "evodyn/tasks/walker/task.hpp"
#include "support/body_gene_configs.hpp"
#include "support/random_params.hpp"

namespace evodyn {
namespace {

double error_on_fresh_model(const Config& config, const std::vector<double>& params, std::uint64_t seed) {
  const WalkerModel model(config, true);
  WalkerEpisode episode(model);
  Rng rng(seed);
  return episode.evaluate(params, rng);
}

TEST(GenomeBodyCache, ACachedBodyScoresAsAFreshCompilation) {
  const Config config = testing::walker_with_body_genes();
  const WalkerModel model(config, true);
  WalkerEpisode episode(model);
  const auto a = testing::random_params(model.parameters(), 1);
  const auto b = testing::random_params(model.parameters(), 2);
  ASSERT_NE(model.body_gene_values(a)[0], model.body_gene_values(b)[0]);
  Rng first(5);
  const double error_a = episode.evaluate(a, first);
  Rng other(5);
  const double error_b = episode.evaluate(b, other);  // the episode moves to another body ...
  Rng again(5);
  EXPECT_EQ(episode.evaluate(a, again), error_a);  // ... and back, from the cache
  EXPECT_EQ(model.genome_bodies()->counts().built, 2u);
  EXPECT_EQ(model.genome_bodies()->counts().reused, 1u);
  // The run's progress line: what happened since the last line.
  EXPECT_EQ(model.progress_note().rfind("bodies 2 built, 1 cached (33.3%), ", 0), 0u);
  EXPECT_EQ(model.progress_note().rfind("bodies 0 built, 0 cached (0.0%), ", 0), 0u);
  EXPECT_EQ(error_on_fresh_model(config, a, 5), error_a);
  EXPECT_EQ(error_on_fresh_model(config, b, 5), error_b);
}

TEST(GenomeBodyCache, TheGenesAreTheBodyTheEpisodeWalks) {
  const WalkerModel model(testing::walker_with_body_genes(), true);
  WalkerEpisode episode(model);
  const std::size_t leg_length = model.controller_parameter_count();
  const double standing = model.error_of(0.0, model.settings().duration);
  // A controller that walks on short legs: one that stands still scores the same on any body.
  std::vector<double> params;
  for (std::uint64_t seed = 1; seed < 200 && params.empty(); ++seed) {
    params = testing::random_params(model.parameters(), seed);
    params[leg_length] = 12.5;
    params[leg_length + 2] = 0.4;  // hip range
    Rng rng(4);
    if (episode.evaluate(params, rng) == standing) params.clear();
  }
  ASSERT_FALSE(params.empty());
  episode.configure(params);
  const LegLayout& leg = episode.body().layout().legs.front();
  EXPECT_DOUBLE_EQ(leg.length, 12.5);
  EXPECT_DOUBLE_EQ(leg.angle_max, 0.4);
  EXPECT_DOUBLE_EQ(model.layout().legs.front().length, 15.0) << "the model keeps the template";
  Rng rng(4);
  const double short_legs = episode.evaluate(params, rng);
  params[leg_length] = 19.0;
  Rng same(4);
  EXPECT_NE(episode.evaluate(params, same), short_legs);
}

}  // namespace
}  // namespace evodyn
