# Frictional-disk discrete-element model: contacts, neighbour lists, protocols, LAMMPS bridge.
set(dem_openmp "")
if(OpenMP_CXX_FOUND)
  set(dem_openmp OpenMP::OpenMP_CXX)
endif()
rheochaos_add_module(dem DEPENDS base
  SOURCES contact_law.cpp system.cpp neighbor_list.cpp simulation.cpp collision.cpp packing.cpp
          walls_geometry.cpp lammps.cpp fields.cpp particle_stress.cpp
          samples.cpp run_settings.cpp run_state.cpp checkpoint_layout.cpp protocol_loop.cpp
          shear_runs.cpp stress_runs.cpp
  PRIVATE_LIBS ${dem_openmp})
