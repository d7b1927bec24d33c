// Rank 0's evaluator: a batch of genomes run over the job (batch.hpp); the errors land in their
// genomes' slots.
#include <algorithm>

#include "batch.hpp"
#include "evodyn/base/stop_request.hpp"
#include "evodyn/experiment/experiment.hpp"

namespace evodyn {
namespace {

using cluster::MessageKind;
using cluster::MessageWriter;

class MpiEvaluator final : public Evaluator, cluster::BatchWork {
 public:
  MpiEvaluator(Cluster::State& state, const Config& config, TaskModelPtr model, int threads)
      : state_(state), model_(std::move(model)), local_(make_evaluator(model_, threads)), id_(state.next_model++) {
    threads_.assign(state_.workers.size(), 0);
    MessageWriter load(MessageKind::Load);
    load.put(id_);
    load.put<std::int32_t>(threads);
    load.put_string(config.to_json().dump());
    const std::vector<char> bytes = load.take();
    for (const auto& w : state_.workers)
      if (w.answering) cluster::send_message(w.rank, cluster::kCommandTag, bytes);
    collect_loaded(config);
  }

  ~MpiEvaluator() override {
    if (state_.stopped) return;
    MessageWriter free(MessageKind::Free);
    free.put(id_);
    const std::vector<char> bytes = free.take();
    for (const auto& w : state_.workers)
      if (w.answering) cluster::send_message(w.rank, cluster::kCommandTag, bytes);
  }

  BatchResult evaluate(std::span<const std::vector<double>> params, std::span<const std::uint64_t> seeds) override {
    batch_ = ++state_.next_batch;
    params_ = params;
    seeds_ = seeds;
    result_ = BatchResult{};
    result_.errors.assign(params.size(), 0.0);
    cluster::run_batch(state_, outbox_, params.size(), threads_, local_->workers(), *this);
    return std::move(result_);
  }

  int workers() const override {
    int total = local_->workers();
    for (int t : threads_) total += t;
    return total;
  }

 private:
  void collect_loaded(const Config& config) {
    std::size_t waiting = 0;
    for (const auto& w : state_.workers) waiting += w.answering;
    std::string mismatch;
    cluster::IdleWait idle;
    try {
      while (waiting > 0) {
        auto received = cluster::poll_message(MPI_ANY_SOURCE, cluster::kReplyTag);
        if (!received) {
          throw_if_stop_requested();
          idle.pause();
          continue;
        }
        cluster::take_common_reply(state_, outbox_, *received);
        auto& m = received->message;
        if (m.kind() != MessageKind::Loaded || m.get<std::uint32_t>() != id_) continue;
        auto& w = state_.worker(received->source);
        threads_[static_cast<std::size_t>(received->source - 1)] = m.get<std::int32_t>();
        w.pid = static_cast<long>(m.get<std::int64_t>());
        w.host = m.get_string();
        const std::string fingerprint = m.get_string();
        if (fingerprint != model_->fingerprint() && mismatch.empty())
          mismatch = state_.describe(received->source) + ": " + files_read_text(config) +
                     " is not the file rank 0 read on host " + state_.host + " (fingerprint " + fingerprint +
                     " against " + model_->fingerprint() + "); every host must hold the same files";
        --waiting;
      }
    } catch (const StopRequested& stop) {
      cluster::wind_down(state_, outbox_, stop.signal());
    }
    if (!mismatch.empty()) throw Error(mismatch);
  }

  void send(std::size_t w, std::size_t first, std::size_t count) override {
    const std::size_t param_count = params_[first].size();
    std::vector<double> flat;
    flat.reserve(count * param_count);
    for (std::size_t i = first; i < first + count; ++i) flat.insert(flat.end(), params_[i].begin(), params_[i].end());
    MessageWriter chunk(MessageKind::Evaluate);
    chunk.put(id_);
    chunk.put(batch_);
    chunk.put<std::uint64_t>(first);
    chunk.put<std::uint32_t>(static_cast<std::uint32_t>(param_count));
    chunk.put_array(std::span<const double>(flat));
    chunk.put_array(seeds_.subspan(first, count));
    outbox_.post(state_.workers[w].rank, cluster::kCommandTag, chunk.take());
  }

  void run_here(std::size_t first, std::size_t count) override {
    const BatchResult part = local_->evaluate(params_.subspan(first, count), seeds_.subspan(first, count));
    std::copy(part.errors.begin(), part.errors.end(), result_.errors.begin() + static_cast<std::ptrdiff_t>(first));
    result_.diverged += part.diverged;
  }

  std::size_t take_reply(cluster::MessageReader& m) override {
    if (m.kind() != MessageKind::Results || m.get<std::uint64_t>() != batch_) return 0;
    const auto first = m.get<std::uint64_t>();
    const auto errors = m.get_array<double>();
    if (first + errors.size() > result_.errors.size()) throw Error("a worker's results fall outside the batch");
    std::copy(errors.begin(), errors.end(), result_.errors.begin() + static_cast<std::ptrdiff_t>(first));
    result_.diverged += m.get<std::uint64_t>();
    return errors.size();
  }

  Cluster::State& state_;
  TaskModelPtr model_;
  std::unique_ptr<Evaluator> local_;
  std::uint32_t id_;
  std::vector<int> threads_;  // per worker, as it reported
  cluster::Outbox outbox_;
  std::uint64_t batch_ = 0;
  std::span<const std::vector<double>> params_;
  std::span<const std::uint64_t> seeds_;
  BatchResult result_;
};

}  // namespace

std::unique_ptr<Evaluator> make_mpi_evaluator(Cluster::State& state, const Config& config, TaskModelPtr model,
                                              int threads) {
  return std::make_unique<MpiEvaluator>(state, config, std::move(model), threads);
}

}  // namespace evodyn
