# Thread-safety tests (label `threads`): also built and run under ThreadSanitizer by
# scripts/test.sh. Add a test here when code gains a thread-safety promise.
rheochaos_add_test(test_threads threads test_parallel_runs.cpp test_fft_plans.cpp test_shared_system.cpp
  test_parallel_sweep.cpp test_dem_team.cpp)
