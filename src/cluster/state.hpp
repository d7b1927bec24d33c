#pragma once
// What rank 0 knows of the job: its workers, whether each still answers, and the counters that
// keep the models and batches of one session apart.
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "evodyn/cluster/cluster.hpp"

namespace evodyn {

struct Cluster::State {
  struct Worker {
    int rank = 0;
    std::string host;  // known once the worker loaded a first model
    long pid = 0;
    bool answering = true;  // false: it stopped on a signal, or was lost
  };

  TaskCatalog catalog;
  int rank = 0, size = 1;
  std::string host;
  std::vector<Worker> workers;  // ranks 1 .. size - 1, on rank 0
  std::uint32_t next_model = 0;
  std::uint64_t next_batch = 0;
  // The job stopped (a signal, a lost rank): no batch runs after.
  bool stopped = false;
  // A worker never answered: MPI_Finalize would wait for it forever, so rank 0 leaves without.
  bool lost = false;
  // The jobs every rank offers by name (Cluster::offer).
  std::map<std::string, IndexedJob> jobs;

  Worker& worker(int rank_of) { return workers.at(static_cast<std::size_t>(rank_of - 1)); }
  // "rank 2 (pid 4711 on host node7)".
  std::string describe(int rank_of);
};

// A worker rank's loop (worker.cpp); its exit status.
int serve_as_worker(Cluster::State& state);
// Rank 0's evaluator over every rank (mpi_evaluator.cpp).
std::unique_ptr<Evaluator> make_mpi_evaluator(Cluster::State& state, const Config& config, TaskModelPtr model,
                                              int threads);

namespace cluster {

// How long rank 0 waits, after a stop, for every worker to say it stopped: less than the
// second mpirun gives a rank between SIGTERM and SIGKILL (odls_base_sigkill_timeout).
inline constexpr std::chrono::milliseconds kStopGrace{600};

}  // namespace cluster
}  // namespace evodyn
