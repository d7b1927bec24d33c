#include "evodyn/eval/evaluator.hpp"
#include "support/experiments.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>


namespace evodyn {
namespace {

struct Batch {
  std::vector<std::vector<double>> params;
  std::vector<std::uint64_t> seeds;
};

Batch random_batch(std::size_t n, std::size_t dims) {
  Batch b;
  Rng rng(7);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> p(dims);
    for (double& x : p) x = rng.uniform(-16, 16);
    b.params.push_back(p);
    b.seeds.push_back(stream_seed(3, 0, i));
  }
  return b;
}

TaskModelPtr sphere(double diverge_above) {
  Config config = testing::defaults("noisy_sphere");
  config.set("task.diverge_above", diverge_above);
  return load_task_model(config, testing::test_tasks());
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Evaluator, OneAndTwoThreadsGiveBitIdenticalErrors) {
  const Batch batch = random_batch(257, 4);
  const BatchResult serial = make_evaluator(sphere(1e9), 1)->evaluate(batch.params, batch.seeds);
  const auto threaded_evaluator = make_evaluator(sphere(1e9), 2);
  EXPECT_EQ(threaded_evaluator->workers(), 2);
  for (int repeat = 0; repeat < 3; ++repeat) {
    const BatchResult threaded = threaded_evaluator->evaluate(batch.params, batch.seeds);
    EXPECT_TRUE(bit_identical(serial.errors, threaded.errors)) << "repeat " << repeat;
    EXPECT_EQ(threaded.diverged, 0u);
  }
  // The noise comes from each genome's own seed: a different seed changes the score.
  std::vector<std::uint64_t> other = batch.seeds;
  other[0] ^= 1;
  const BatchResult reseeded = make_evaluator(sphere(1e9), 1)->evaluate(batch.params, other);
  EXPECT_NE(reseeded.errors[0], serial.errors[0]);
  EXPECT_EQ(reseeded.errors[1], serial.errors[1]);
}

TEST(Evaluator, DivergedGenomesGetTheWorstErrorAndAreCountedWhateverTheThreads) {
  const Batch batch = random_batch(200, 3);
  std::size_t expected_diverged = 0;
  for (const auto& p : batch.params) expected_diverged += p[0] > 8.0;
  ASSERT_GT(expected_diverged, 10u);
  const BatchResult serial = make_evaluator(sphere(8.0), 1)->evaluate(batch.params, batch.seeds);
  const BatchResult threaded = make_evaluator(sphere(8.0), 2)->evaluate(batch.params, batch.seeds);
  EXPECT_EQ(serial.diverged, expected_diverged);
  EXPECT_EQ(threaded.diverged, expected_diverged);
  EXPECT_TRUE(bit_identical(serial.errors, threaded.errors));
  for (std::size_t i = 0; i < batch.params.size(); ++i)
    if (batch.params[i][0] > 8.0) EXPECT_EQ(threaded.errors[i], 1e6) << i;
    else EXPECT_LT(threaded.errors[i], 1e6) << i;
}

// A task that fails for a reason other than divergence (the error must reach the caller) and
// counts the episodes it starts.
class FailingModel final : public TaskModel {
 public:
  const std::vector<ParamSpec>& parameters() const override { return params_; }
  double worst_error() const override { return 2.0; }
  std::unique_ptr<Episode> start_episode() const override {
    ++episodes_started;
    return std::make_unique<Failing>();
  }
  mutable std::atomic<int> episodes_started{0};

 private:
  class Failing final : public Episode {
   public:
    double evaluate(std::span<const double> p, Rng&) override {
      if (p[0] > 0) throw Error("broken task");
      return 1.0;
    }
  };
  std::vector<ParamSpec> params_{{"w", ParamKind::Weight}};
};

TEST(Evaluator, EveryWorkerStartsOneEpisodeOfTheOneModel) {
  const auto model = std::make_shared<FailingModel>();
  const auto evaluator = make_evaluator(model, 2);
  std::vector<std::vector<double>> params(64, std::vector<double>{-1.0});
  evaluator->evaluate(params, std::vector<std::uint64_t>(64, 1));
  evaluator->evaluate(params, std::vector<std::uint64_t>(64, 2));
  EXPECT_EQ(model->episodes_started.load(), 2) << "episodes are made once per worker, not per batch or genome";
}

TEST(Evaluator, OtherTaskErrorsPropagateAndTheEvaluatorStaysUsable) {
  auto evaluator = make_evaluator(std::make_shared<FailingModel>(), 2);
  std::vector<std::vector<double>> params(50, std::vector<double>{-1.0});
  params[17][0] = 1.0;
  const std::vector<std::uint64_t> seeds(50, 1);
  EXPECT_THROW(evaluator->evaluate(params, seeds), Error);
  params[17][0] = -1.0;
  const BatchResult ok = evaluator->evaluate(params, seeds);
  EXPECT_EQ(ok.errors, std::vector<double>(50, 1.0));
}

}  // namespace
}  // namespace evodyn
