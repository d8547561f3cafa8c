rheochaos_add_test(test_sweep unit test_sweep_grid.cpp test_sweep_run.cpp)
