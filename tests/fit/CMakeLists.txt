rheochaos_add_test(test_fit unit test_least_squares.cpp test_flow_curve_fit.cpp test_power_law_fit.cpp
                   test_gamma_fit.cpp test_flow_curve_constraints.cpp test_gamma_statistics_fit.cpp test_serial_correlation.cpp
                   test_gamma_profile.cpp test_statistics_chi2.cpp)
rheochaos_add_test(test_fit_validation validation test_gamma_fit_pulls.cpp test_gamma_statistics_chaos.cpp)
