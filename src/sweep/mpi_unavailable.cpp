// The MPI driver of a build without MPI.
#include <stdexcept>

#include "rheochaos/sweep/mpi.hpp"

namespace rheochaos::sweep {

bool mpi_available() { return false; }

Summary run_sweep_mpi(const Settings&, const Output&, const RowObserver&, const std::atomic<bool>*) {
  throw std::runtime_error("this rheochaos was built without MPI (install libopenmpi-dev and reconfigure); "
                           "run the sweep without mpirun, or with --task-index/--task-count");
}

}  // namespace rheochaos::sweep
