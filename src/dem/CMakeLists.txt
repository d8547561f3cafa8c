target_sources(rheochaos PRIVATE
  contact_law.cpp
  system.cpp
  neighbor_list.cpp
  simulation.cpp
  collision.cpp
  packing.cpp
  shear.cpp
  lammps.cpp
  fields.cpp)
if(OpenMP_CXX_FOUND)
  target_link_libraries(rheochaos PRIVATE OpenMP::OpenMP_CXX)
endif()
