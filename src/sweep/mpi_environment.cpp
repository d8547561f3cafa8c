#include <cstdlib>

#include "rheochaos/sweep/mpi.hpp"

namespace rheochaos::sweep {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

}  // namespace rheochaos::sweep
