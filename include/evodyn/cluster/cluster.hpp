#pragma once
// Evaluation across the ranks of an MPI job (Open MPI's mpirun), beside the thread pool. Rank 0
// runs the command: the GA and every file. Every other rank takes the configs rank 0 sends, loads
// the same task models from its own host's files, and evaluates the genomes rank 0 hands out in
// chunks on demand, with its own threads. Each genome's error depends only on its parameters and
// seed, so the results are those of one process, whatever the ranks and threads.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "evodyn/eval/evaluator.hpp"

namespace evodyn {

// Whether this build can run across MPI ranks (it was built with Open MPI).
bool cluster_supported();
// Whether an MPI launcher (mpirun, mpiexec, srun) started this process, read off the
// environment it sets: the program then joins the job, otherwise it never touches MPI.
bool started_by_mpi_launcher();

// A job every rank knows by name: a request (the same text on every rank) and an index give a
// result text. Rank 0 hands the indices out as it hands out genomes (walks of `analyze gait`).
using IndexedJob = std::function<std::string(const std::string& request, std::uint64_t index)>;

class Cluster {
 public:
  // Joins the job (MPI_Init_thread); `catalog` holds the task kinds workers load. Throws Error
  // in a build without MPI.
  Cluster(int& argc, char**& argv, TaskCatalog catalog);
  // Rank 0: every worker still answering is told to quit and is waited for; then MPI_Finalize.
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  int rank() const;
  int size() const;
  // Ranks > 0: evaluates what rank 0 sends until it says quit; returns the exit status (0, or
  // 128 + the signal that stopped it).
  int serve();
  // Rank 0: evaluators that spread every batch over all ranks, rank 0 included. Each checks at
  // its start that every rank loaded a model of the same fingerprint (the same body files).
  EvaluatorFactory evaluators();
  // Every rank, before serve(): a job rank 0 may hand out.
  void offer(const std::string& name, IndexedJob job);
  // Rank 0: job(request, k) for k = 0 .. count - 1 over every rank (one thread of each), in
  // chunks as genomes are; the results in index order.
  std::vector<std::string> map(const std::string& name, const std::string& request, std::uint64_t count);

  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace evodyn
