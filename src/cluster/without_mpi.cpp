// A build without MPI: one process, threads only. `evodyn info` says so.
#include "evodyn/cluster/cluster.hpp"

namespace evodyn {

struct Cluster::State {};

bool cluster_supported() { return false; }

Cluster::Cluster(int&, char**&, TaskCatalog) {
  throw Error("this build of evodyn has no MPI (install libopenmpi-dev and rebuild: scripts/install-deps.sh)");
}
Cluster::~Cluster() = default;
int Cluster::rank() const { return 0; }
int Cluster::size() const { return 1; }
int Cluster::serve() { return 0; }
EvaluatorFactory Cluster::evaluators() { return {}; }
void Cluster::offer(const std::string&, IndexedJob) {}
std::vector<std::string> Cluster::map(const std::string&, const std::string&, std::uint64_t) { return {}; }

}  // namespace evodyn
