rheochaos_add_test(test_pde_unit unit test_pde_jacobian.cpp test_pde_settings.cpp test_pde_discretisation.cpp
                   test_pde_fourier.cpp
                   test_pde_linear_solvers.cpp)
rheochaos_add_test(test_pde_validation validation test_pde_linear.cpp test_pde_consistency.cpp test_pde_kernels.cpp
                   test_pde_relaxation.cpp)
rheochaos_add_test(test_pde_convergence convergence test_pde_convergence.cpp)
