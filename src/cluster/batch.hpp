#pragma once
// Rank 0 running one batch over the job: items (genomes, walks) go out in chunks that shrink as
// the batch runs out (guided self-scheduling: each holds half of the unassigned items per thread
// of the job, so the first are worth a message and the last hold one item per thread); each
// worker keeps two in hand (one to work on, one already sent) and gets the next as it returns
// one; rank 0 works through chunks itself between looking at its mailbox.
#include <functional>
#include <cstddef>
#include <span>

#include "state.hpp"
#include "transport.hpp"

namespace evodyn::cluster {

// What a kind of batch sends, does and reads; run_batch decides who does which items.
class BatchWork {
 public:
  virtual ~BatchWork() = default;
  // Posts items [first, first + count) to the worker at `index` of State::workers.
  virtual void send(std::size_t worker, std::size_t first, std::size_t count) = 0;
  // Does them on rank 0.
  virtual void run_here(std::size_t first, std::size_t count) = 0;
  // A worker's reply: the items of this batch it completed, or 0 for a reply of another batch.
  virtual std::size_t take_reply(MessageReader& reply) = 0;
};

// Runs `items` items of `work`; worker_threads[i] is the thread count of State::workers[i].
// A worker's error is rethrown as an Error naming it; a stop winds the job down (wind_down).
void run_batch(Cluster::State& state, Outbox& outbox, std::size_t items, std::span<const int> worker_threads,
               int local_threads, BatchWork& work);

// A reply every batch reads the same way: a worker's error (thrown, naming it) or its stop.
void take_common_reply(Cluster::State& state, Outbox& outbox, Received& received);

// Rank 0 was asked to stop: every worker was too (mpirun signals them all). Those that say so
// within the grace period stopped cleanly, and StopRequested(signal) is thrown; one that does
// not was lost, and WorkerLost names it. No batch runs after.
[[noreturn]] void wind_down(Cluster::State& state, Outbox& outbox, int signal);

// Reads replies until every worker has said its last word (Bye after Quit, or Stopping after a
// signal), skipping results no one wants any more, or until `give_up()`; true when all did.
bool await_last_words(Cluster::State& state, const std::function<bool()>& give_up);

}  // namespace evodyn::cluster
