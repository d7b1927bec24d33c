#include "evodyn/eval/evaluator.hpp"

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "evodyn/base/parallel_for.hpp"
#include "evodyn/base/stop_request.hpp"

namespace evodyn {

double evaluate_guarded(const TaskModel& model, Episode& episode, std::span<const double> params, std::uint64_t seed,
                        bool& diverged) {
  // Between genomes, so a stop request ends a long batch promptly and no result is half-made.
  throw_if_stop_requested();
  Rng rng(seed);
  try {
    diverged = false;
    return episode.evaluate(params, rng);
  } catch (const EpisodeDiverged&) {
    diverged = true;
    return model.worst_error();
  }
}

namespace {

class SerialEvaluator final : public Evaluator {
 public:
  explicit SerialEvaluator(TaskModelPtr model) : model_(std::move(model)), episode_(model_->start_episode()) {}
  BatchResult evaluate(std::span<const std::vector<double>> params,
                       std::span<const std::uint64_t> seeds) override {
    BatchResult result;
    result.errors.resize(params.size());
    for (std::size_t i = 0; i < params.size(); ++i) {
      bool diverged = false;
      result.errors[i] = evaluate_guarded(*model_, *episode_, params[i], seeds[i], diverged);
      result.diverged += diverged;
    }
    return result;
  }
  int workers() const override { return 1; }

 private:
  TaskModelPtr model_;
  std::unique_ptr<Episode> episode_;
};

// Persistent workers, each owning an episode of the shared model; genomes are handed out
// through an atomic counter, and each writes only its own slot of the result.
class ThreadedEvaluator final : public Evaluator {
 public:
  ThreadedEvaluator(TaskModelPtr model, int threads) : model_(std::move(model)) {
    episodes_.reserve(threads);
    for (int t = 0; t < threads; ++t) episodes_.push_back(model_->start_episode());
    for (int t = 0; t < threads; ++t) threads_.emplace_back([this, t] { worker(t); });
  }
  ~ThreadedEvaluator() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& thread : threads_) thread.join();
  }

  BatchResult evaluate(std::span<const std::vector<double>> params,
                       std::span<const std::uint64_t> seeds) override {
    BatchResult result;
    result.errors.resize(params.size());
    diverged_flags_.assign(params.size(), 0);
    {
      std::lock_guard lock(mutex_);
      params_ = params;
      seeds_ = seeds;
      out_ = result.errors.data();
      next_.store(0);
      busy_ = static_cast<int>(threads_.size());
      failure_ = nullptr;
      ++batch_;
    }
    wake_.notify_all();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    if (failure_) std::rethrow_exception(failure_);
    for (auto flag : diverged_flags_) result.diverged += flag;
    return result;
  }
  int workers() const override { return static_cast<int>(threads_.size()); }

 private:
  void worker(int t) {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || batch_ != seen; });
        if (stopping_) return;
        seen = batch_;
      }
      try {
        for (std::size_t i; (i = next_.fetch_add(1)) < params_.size();) {
          bool diverged = false;
          out_[i] = evaluate_guarded(*model_, *episodes_[t], params_[i], seeds_[i], diverged);
          diverged_flags_[i] = diverged;
        }
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
        next_.store(params_.size());
      }
      std::lock_guard lock(mutex_);
      if (--busy_ == 0) done_.notify_one();
    }
  }

  TaskModelPtr model_;
  std::vector<std::unique_ptr<Episode>> episodes_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  bool stopping_ = false;
  std::uint64_t batch_ = 0;
  int busy_ = 0;
  std::exception_ptr failure_;
  std::span<const std::vector<double>> params_;
  std::span<const std::uint64_t> seeds_;
  double* out_ = nullptr;
  std::vector<std::uint8_t> diverged_flags_;
  std::atomic<std::size_t> next_{0};
};

}  // namespace

std::unique_ptr<Evaluator> make_evaluator(TaskModelPtr model, int threads) {
  threads = resolved_threads(threads);
  if (threads == 1) return std::make_unique<SerialEvaluator>(std::move(model));
  return std::make_unique<ThreadedEvaluator>(std::move(model), threads);
}

std::unique_ptr<Evaluator> make_evaluator(const EvaluatorFactory& factory, const Config& config, TaskModelPtr model,
                                          int threads) {
  return factory ? factory(config, std::move(model), threads) : make_evaluator(std::move(model), threads);
}

}  // namespace evodyn
