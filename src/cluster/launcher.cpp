#include <cstdlib>

#include "evodyn/cluster/cluster.hpp"

namespace evodyn {

bool started_by_mpi_launcher() {
  // Open MPI's mpirun, then the PMI and PMIx variables of other launchers (Slurm's srun, MPICH's hydra).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace evodyn
