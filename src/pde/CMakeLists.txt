target_sources(rheochaos PRIVATE
  discretisation.cpp
  semi_discrete_system.cpp
  sundials_solvers.cpp
  integrator.cpp)
target_link_libraries(rheochaos PRIVATE
  SUNDIALS::cvode_shared SUNDIALS::ida_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixband_shared SUNDIALS::sunmatrixdense_shared
  SUNDIALS::sunlinsolband_shared SUNDIALS::sunlinsoldense_shared)
