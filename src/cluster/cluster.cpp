#include "evodyn/cluster/cluster.hpp"

#include <mpi.h>

#include <optional>

#include "evodyn/base/stop_request.hpp"
#include "batch.hpp"
#include "state.hpp"
#include "transport.hpp"

namespace evodyn {

bool cluster_supported() { return true; }

std::string Cluster::State::describe(int rank_of) {
  const Worker& w = worker(rank_of);
  std::string text = "rank " + std::to_string(rank_of);
  if (w.pid) text += " (pid " + std::to_string(w.pid) + " on host " + w.host + ")";
  return text;
}

Cluster::Cluster(int& argc, char**& argv, TaskCatalog catalog) : state_(std::make_unique<State>()) {
  // Only the main thread calls MPI; the evaluation threads never do.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  state_->catalog = catalog;
  MPI_Comm_rank(MPI_COMM_WORLD, &state_->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &state_->size);
  char host[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  MPI_Get_processor_name(host, &length);
  state_->host.assign(host, static_cast<std::size_t>(length));
  if (state_->rank == 0)
    for (int r = 1; r < state_->size; ++r) state_->workers.push_back({r});
}

Cluster::~Cluster() {
  if (state_->rank == 0) {
    for (const auto& w : state_->workers)
      if (w.answering) cluster::send_message(w.rank, cluster::kCommandTag, cluster::MessageWriter(cluster::MessageKind::Quit).take());
    // Without a stop, every worker answers Quit in the end; after one, those that have not said
    // they stopped within the grace period are lost.
    std::optional<std::chrono::steady_clock::time_point> give_up;
    auto past_grace = [&] {
      if (stop_requested() && !give_up) give_up = std::chrono::steady_clock::now() + cluster::kStopGrace;
      return give_up && std::chrono::steady_clock::now() > *give_up;
    };
    if (!state_->lost && !cluster::await_last_words(*state_, past_grace)) state_->lost = true;
  }
  // A lost rank never reaches MPI_Finalize, which would wait for it; mpirun ends the job.
  if (!state_->lost) MPI_Finalize();
}

int Cluster::rank() const { return state_->rank; }
int Cluster::size() const { return state_->size; }
int Cluster::serve() { return serve_as_worker(*state_); }

EvaluatorFactory Cluster::evaluators() {
  return [state = state_.get()](const Config& config, TaskModelPtr model, int threads) {
    return make_mpi_evaluator(*state, config, std::move(model), threads);
  };
}

}  // namespace evodyn
