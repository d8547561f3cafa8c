# Sweeps: grids over (phi, sigma, Gamma, L), one classified run per (point, initial condition),
# scheduled dynamically over threads or MPI ranks, rows into a resumable file (io's RowLog).
# MPI (Debian's Open MPI) stays private: without it the MPI driver is a stub that says so.
set(rheochaos_sweep_sources axis.cpp grid.cpp settings.cpp row.cpp scheduler.cpp sweep_run.cpp mpi_environment.cpp)
set(rheochaos_sweep_libs Threads::Threads)
if(RHEOCHAOS_HAVE_MPI)
  list(APPEND rheochaos_sweep_sources mpi_session.cpp mpi_driver.cpp)
  list(APPEND rheochaos_sweep_libs MPI::MPI_CXX)
else()
  list(APPEND rheochaos_sweep_sources mpi_unavailable.cpp)
endif()
rheochaos_add_module(sweep DEPENDS analysis io
  SOURCES ${rheochaos_sweep_sources}
  PRIVATE_LIBS ${rheochaos_sweep_libs})
# The C API only (Open MPI's mpi.h otherwise pulls in the deprecated C++ bindings).
target_compile_definitions(rheochaos_sweep PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
