// Rank 0's side of Cluster::map: the indices of an offered job run over the job as a batch.
#include "batch.hpp"
#include "evodyn/base/stop_request.hpp"

namespace evodyn {
namespace {

using cluster::MessageKind;
using cluster::MessageWriter;

class IndexedBatch final : public cluster::BatchWork {
 public:
  IndexedBatch(Cluster::State& state, cluster::Outbox& outbox, const std::string& name, const std::string& request,
               std::uint64_t count)
      : state_(state), outbox_(outbox), name_(name), request_(request), batch_(++state.next_batch), results_(count) {}

  std::vector<std::string> take_results() { return std::move(results_); }

  void send(std::size_t w, std::size_t first, std::size_t count) override {
    MessageWriter chunk(MessageKind::Map);
    chunk.put(batch_);
    chunk.put_string(name_);
    chunk.put_string(request_);
    chunk.put<std::uint64_t>(first);
    chunk.put<std::uint64_t>(count);
    outbox_.post(state_.workers[w].rank, cluster::kCommandTag, chunk.take());
  }

  void run_here(std::size_t first, std::size_t count) override {
    const IndexedJob& job = state_.jobs.at(name_);
    for (std::size_t k = first; k < first + count; ++k) {
      throw_if_stop_requested();
      results_[k] = job(request_, k);
    }
  }

  std::size_t take_reply(cluster::MessageReader& m) override {
    if (m.kind() != MessageKind::Mapped || m.get<std::uint64_t>() != batch_) return 0;
    const auto first = m.get<std::uint64_t>();
    const auto count = m.get<std::uint64_t>();
    if (first + count > results_.size()) throw Error("a worker's results fall outside the batch");
    for (std::uint64_t k = first; k < first + count; ++k) results_[k] = m.get_string();
    return count;
  }

 private:
  Cluster::State& state_;
  cluster::Outbox& outbox_;
  const std::string& name_;
  const std::string& request_;
  std::uint64_t batch_;
  std::vector<std::string> results_;
};

}  // namespace

void Cluster::offer(const std::string& name, IndexedJob job) { state_->jobs[name] = std::move(job); }

std::vector<std::string> Cluster::map(const std::string& name, const std::string& request, std::uint64_t count) {
  if (!state_->jobs.count(name)) throw Error("no job named '" + name + "' is offered");
  cluster::Outbox outbox;
  IndexedBatch work(*state_, outbox, name, request, count);
  // One index at a time per rank: the jobs run on one thread of each.
  const std::vector<int> one_thread_each(state_->workers.size(), 1);
  cluster::run_batch(*state_, outbox, count, one_thread_each, 1, work);
  return work.take_results();
}

}  // namespace evodyn
