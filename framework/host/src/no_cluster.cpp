// The Cluster of a build without MPI (NEUROEVO_MPI=OFF, or no MPI found): always one process.
#include "neuroevo/host/cluster.hpp"

namespace neuroevo {

std::unique_ptr<Cluster> join_cluster(int& /*argc*/, char**& /*argv*/) {
  return nullptr;
}

bool built_with_mpi() {
  return false;
}

}  // namespace neuroevo
