#pragma once
// A sweep across MPI ranks (Open MPI; built when CMake finds MPI): `mpirun -n P rheochaos
// sweep …`. Rank 0 reads the file back (resume), hands the missing tasks out one at a time to
// whichever rank asks (dynamic scheduling), computes tasks itself on a second thread, and alone
// writes the file (sweep_run.hpp: rows as they arrive, sorted once complete); the other ranks
// compute and send their rows back as text, which is bit-identical to the values. The file is
// the same as a serial run's. MPI itself stays inside the library's sources.
#include <atomic>

#include "rheochaos/sweep/sweep_run.hpp"

namespace rheochaos::sweep {

// Whether this build has the MPI driver.
[[nodiscard]] bool mpi_available();
// Whether this process was started by mpirun/mpiexec (Open MPI's, or a PMI launcher's,
// environment), so that run_sweep_mpi is the driver to use.
[[nodiscard]] bool launched_by_mpi();

// Initialises and finalises MPI. Bad settings, more ranks than tasks, or a file that cannot be
// started (refused resume, …) are found before any task: rank 0 throws std::invalid_argument,
// the other ranks return a worker's summary with exit code 0 (rank 0 reports; its exit code is
// the job's). std::runtime_error without MPI in this build. `observer` is called on rank 0. On
// ranks other than 0 the summary is a worker's (Summary::is_worker).
// job-array output (task_count > 1) is refused: MPI and job arrays are two ways of doing the same.
Summary run_sweep_mpi(const Settings& settings, const Output& output, const RowObserver& observer = {},
                      const std::atomic<bool>* stop = nullptr);

}  // namespace rheochaos::sweep
