rheochaos_add_test(test_model unit test_flow_curve.cpp test_packing_law.cpp)
rheochaos_add_test(test_analysis unit test_critical_points.cpp test_linear_stability.cpp
                   test_discrete_spectrum.cpp test_phase_diagram.cpp)
rheochaos_add_test(test_numerics unit test_roots.cpp)
