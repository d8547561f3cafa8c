# Spatial discretisation, the semi-discrete system and the PDE's time integration (through ode/).
rheochaos_add_module(pde DEPENDS model numerics ode stability
  SOURCES finite_difference_laplacian.cpp discretisation.cpp fourier_second_derivative.cpp semi_discrete_system.cpp
          ode_adapter.cpp solver_settings.cpp grid_settings.cpp output_schedule.cpp
          problem.cpp run_statistics.cpp run.cpp
  PUBLIC_LIBS Eigen3::Eigen)
