#include "batch.hpp"

#include <algorithm>
#include <numeric>

#include "evodyn/base/stop_request.hpp"

namespace evodyn::cluster {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kShareDivisor = 2;
constexpr int kChunksInHand = 2;

// A worker's error ends the batch, as it would in one process; it names the rank and its host.
[[noreturn]] void worker_failed(Cluster::State& state, Received& received) {
  auto& w = state.worker(received.source);
  w.pid = static_cast<long>(received.message.get<std::int64_t>());
  w.host = received.message.get_string();
  throw Error(state.describe(received.source) + ": " + received.message.get_string());
}

// A worker stopped on a signal of its own: mpirun stops every rank (rank 0's own signal is on
// its way), or someone signalled that rank alone. Either way the job cannot go on.
[[noreturn]] void worker_stopped(Cluster::State& state, Outbox& outbox, int rank) {
  state.worker(rank).answering = false;
  const auto deadline = Clock::now() + kStopGrace;
  while (!stop_requested() && Clock::now() < deadline) IdleWait().pause();
  if (stop_requested()) wind_down(state, outbox, stop_signal());
  state.stopped = true;
  outbox.abandon();
  throw WorkerLost(state.describe(rank) + " was stopped by a signal of its own");
}

}  // namespace

void take_common_reply(Cluster::State& state, Outbox& outbox, Received& received) {
  if (received.message.kind() == MessageKind::Stopping) worker_stopped(state, outbox, received.source);
  if (received.message.kind() == MessageKind::Failed) worker_failed(state, received);
}

void wind_down(Cluster::State& state, Outbox& outbox, int signal) {
  state.stopped = true;
  outbox.abandon();
  const auto deadline = Clock::now() + kStopGrace;
  if (!await_last_words(state, [&] { return Clock::now() > deadline; })) {
    std::string lost;
    for (auto& w : state.workers)
      if (w.answering) {
        w.answering = false;
        lost += (lost.empty() ? "" : ", ") + state.describe(w.rank);
      }
    state.lost = true;
    throw WorkerLost(lost + " stopped answering");
  }
  throw StopRequested(signal);
}

bool await_last_words(Cluster::State& state, const std::function<bool()>& give_up) {
  auto any_answering = [&] {
    return std::any_of(state.workers.begin(), state.workers.end(), [](const auto& w) { return w.answering; });
  };
  IdleWait idle;
  while (any_answering()) {
    auto received = poll_message(MPI_ANY_SOURCE, kReplyTag);
    if (received) {
      const auto kind = received->message.kind();
      if (kind == MessageKind::Bye || kind == MessageKind::Stopping) state.worker(received->source).answering = false;
      continue;
    }
    if (give_up()) return false;
    idle.pause();
  }
  return true;
}

void run_batch(Cluster::State& state, Outbox& outbox, std::size_t items, std::span<const int> worker_threads,
               int local_threads, BatchWork& work) {
  if (state.stopped) throw Error("a batch across ranks after the job stopped");
  const auto total_threads =
      static_cast<std::size_t>(std::accumulate(worker_threads.begin(), worker_threads.end(), local_threads));
  std::size_t next = 0, done = 0;
  // The next chunk for a rank of `threads`: at least one item per thread.
  auto take = [&](int threads) {
    const std::size_t remaining = items - next;
    const std::size_t share = std::max<std::size_t>(1, remaining / (kShareDivisor * total_threads));
    const std::size_t count = std::min(remaining, share * static_cast<std::size_t>(std::max(1, threads)));
    next += count;
    return count;
  };
  auto send_next = [&](std::size_t w) {
    if (next >= items || !state.workers[w].answering) return;
    const std::size_t first = next;
    work.send(w, first, take(worker_threads[w]));
  };
  try {
    for (int round = 0; round < kChunksInHand; ++round)
      for (std::size_t w = 0; w < state.workers.size(); ++w) send_next(w);
    IdleWait idle;
    while (done < items) {
      bool progressed = false;
      while (auto received = poll_message(MPI_ANY_SOURCE, kReplyTag)) {
        take_common_reply(state, outbox, *received);
        if (const std::size_t completed = work.take_reply(received->message)) {
          done += completed;
          send_next(static_cast<std::size_t>(received->source - 1));
        }
        progressed = true;
      }
      if (next < items) {
        const std::size_t first = next;
        const std::size_t count = take(local_threads);
        work.run_here(first, count);
        done += count;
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
    wind_down(state, outbox, stop.signal());
  }
}

}  // namespace evodyn::cluster
