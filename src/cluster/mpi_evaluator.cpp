// Rank 0's evaluator: a batch is cut into chunks, each worker keeps two in hand (one to work on,
// one already sent), rank 0 works through chunks itself between looking at its mailbox, and a
// worker that finishes one gets the next. Chunks shrink as the batch runs out (guided
// self-scheduling): the first ones carry enough work to be worth a message, the last ones a
// genome per thread, so no rank waits long for the slowest at the end of a generation. The
// errors land in their genomes' slots.
#include <algorithm>
#include <csignal>

#include "evodyn/base/stop_request.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "state.hpp"
#include "transport.hpp"

namespace evodyn {
namespace {

using cluster::MessageKind;
using cluster::MessageWriter;
using Clock = std::chrono::steady_clock;

// A chunk holds this share of the genomes still unassigned, per thread of the job.
constexpr std::size_t kShareDivisor = 2;
constexpr int kChunksInHand = 2;

class MpiEvaluator final : public Evaluator {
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
    if (stopped_) return;
    MessageWriter free(MessageKind::Free);
    free.put(id_);
    const std::vector<char> bytes = free.take();
    for (const auto& w : state_.workers)
      if (w.answering) cluster::send_message(w.rank, cluster::kCommandTag, bytes);
  }

  BatchResult evaluate(std::span<const std::vector<double>> params, std::span<const std::uint64_t> seeds) override {
    if (stopped_) throw Error("evaluation across ranks after the job stopped");
    const std::size_t n = params.size();
    batch_ = ++state_.next_batch;
    params_ = params;
    seeds_ = seeds;
    next_ = 0;
    result_ = BatchResult{};
    result_.errors.assign(n, 0.0);
    std::size_t done = 0;
    try {
      for (int round = 0; round < kChunksInHand; ++round)
        for (std::size_t w = 0; w < state_.workers.size(); ++w) send_chunk(w);
      cluster::IdleWait idle;
      while (done < n) {
        bool progressed = false;
        while (auto received = cluster::poll_message(MPI_ANY_SOURCE, cluster::kReplyTag)) {
          done += take_results(*received);
          progressed = true;
        }
        if (next_ < n) {
          done += evaluate_locally();
          progressed = true;
        }
        if (progressed) {
          idle.reset();
        } else {
          throw_if_stop_requested();
          idle.pause();
        }
      }
    } catch (const StopRequested& stop) {
      wind_down(stop.signal());
    }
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
        auto& m = received->message;
        auto& w = state_.worker(received->source);
        if (m.kind() == MessageKind::Stopping) stopped_on_its_own(received->source);
        if (m.kind() == MessageKind::Failed) failed(*received);
        if (m.kind() != MessageKind::Loaded || m.get<std::uint32_t>() != id_) continue;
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
      wind_down(stop.signal());
    }
    if (!mismatch.empty()) throw Error(mismatch);
  }

  void send_chunk(std::size_t w) {
    if (next_ >= params_.size() || !state_.workers[w].answering) return;
    const std::size_t first = next_;
    const std::size_t count = take(threads_[w]);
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

  // The next chunk for a rank of `threads`: at least a genome per thread.
  std::size_t take(int threads) {
    const std::size_t remaining = params_.size() - next_;
    const auto per_thread = static_cast<std::size_t>(std::max(1, threads));
    const std::size_t share = remaining / (kShareDivisor * static_cast<std::size_t>(workers()));
    const std::size_t count = std::min(remaining, std::max<std::size_t>(1, share) * per_thread);
    next_ += count;
    return count;
  }

  // The genomes whose errors arrived (0 for a message of an earlier batch or another kind).
  std::size_t take_results(cluster::Received& received) {
    auto& m = received.message;
    if (m.kind() == MessageKind::Stopping) stopped_on_its_own(received.source);
    if (m.kind() == MessageKind::Failed) failed(received);
    if (m.kind() != MessageKind::Results || m.get<std::uint64_t>() != batch_) return 0;
    const auto first = m.get<std::uint64_t>();
    const auto errors = m.get_array<double>();
    if (first + errors.size() > result_.errors.size())
      throw Error(state_.describe(received.source) + ": results outside the batch");
    std::copy(errors.begin(), errors.end(), result_.errors.begin() + static_cast<std::ptrdiff_t>(first));
    result_.diverged += m.get<std::uint64_t>();
    send_chunk(static_cast<std::size_t>(received.source - 1));
    return errors.size();
  }

  std::size_t evaluate_locally() {
    const std::size_t first = next_;
    const std::size_t count = take(local_->workers());
    const BatchResult part = local_->evaluate(params_.subspan(first, count), seeds_.subspan(first, count));
    std::copy(part.errors.begin(), part.errors.end(), result_.errors.begin() + static_cast<std::ptrdiff_t>(first));
    result_.diverged += part.diverged;
    return count;
  }

  // A worker's error ends the batch, as it would in one process; it names the rank and its host.
  [[noreturn]] void failed(cluster::Received& received) {
    auto& w = state_.worker(received.source);
    w.pid = static_cast<long>(received.message.get<std::int64_t>());
    w.host = received.message.get_string();
    throw Error(state_.describe(received.source) + ": " + received.message.get_string());
  }

  // A worker stopped on a signal of its own: mpirun stops every rank (rank 0's own signal is on
  // its way), or someone signalled that rank alone. Either way the job cannot go on.
  [[noreturn]] void stopped_on_its_own(int rank) {
    state_.worker(rank).answering = false;
    const auto deadline = Clock::now() + cluster::kStopGrace;
    while (!stop_requested() && Clock::now() < deadline) cluster::IdleWait().pause();
    if (stop_requested()) wind_down(stop_signal());
    stopped_ = true;
    outbox_.abandon();
    throw WorkerLost(state_.describe(rank) + " was stopped by a signal of its own");
  }

  // Rank 0 was asked to stop: every worker was too (mpirun signals them all). Those that say
  // so within the grace period stopped cleanly; one that does not was lost, and is named.
  [[noreturn]] void wind_down(int signal) {
    stopped_ = true;
    outbox_.abandon();
    const auto deadline = Clock::now() + cluster::kStopGrace;
    auto still_answering = [&] {
      return std::any_of(state_.workers.begin(), state_.workers.end(), [](const auto& w) { return w.answering; });
    };
    cluster::IdleWait idle;
    while (still_answering() && Clock::now() < deadline) {
      auto received = cluster::poll_message(MPI_ANY_SOURCE, cluster::kReplyTag);
      if (!received) {
        idle.pause();
        continue;
      }
      if (received->message.kind() == MessageKind::Stopping) state_.worker(received->source).answering = false;
    }
    std::string lost;
    for (auto& w : state_.workers)
      if (w.answering) {
        w.answering = false;
        state_.lost = true;
        lost += (lost.empty() ? "" : ", ") + state_.describe(w.rank);
      }
    if (!lost.empty()) throw WorkerLost(lost + " stopped answering");
    throw StopRequested(signal);
  }

  Cluster::State& state_;
  TaskModelPtr model_;
  std::unique_ptr<Evaluator> local_;
  std::uint32_t id_;
  std::vector<int> threads_;  // per worker, as it reported
  cluster::Outbox outbox_;
  bool stopped_ = false;
  std::uint64_t batch_ = 0;
  std::span<const std::vector<double>> params_;
  std::span<const std::uint64_t> seeds_;
  std::size_t next_ = 0;
  BatchResult result_;
};

}  // namespace

std::unique_ptr<Evaluator> make_mpi_evaluator(Cluster::State& state, const Config& config, TaskModelPtr model,
                                              int threads) {
  return std::make_unique<MpiEvaluator>(state, config, std::move(model), threads);
}

}  // namespace evodyn
