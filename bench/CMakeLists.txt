add_executable(bench_stability bench_stability.cpp)
target_link_libraries(bench_stability PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
add_executable(bench_pde bench_pde.cpp)
target_link_libraries(bench_pde PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
# The vector/linear-solver layer under CVODE/IDA against SUNDIALS' own and LAPACK's (private
# headers of src/ode; LAPACK only for the comparison rows).
add_executable(bench_ode bench_ode.cpp)
target_include_directories(bench_ode PRIVATE ${PROJECT_SOURCE_DIR}/src/ode)
target_link_libraries(bench_ode PRIVATE rheochaos::rheochaos benchmark::benchmark_main
                                        SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixband_shared
                                        SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsolband_shared
                                        SUNDIALS::sunlinsoldense_shared SUNDIALS::generic_shared)
find_package(LAPACK)
if(LAPACK_FOUND)
  target_compile_definitions(bench_ode PRIVATE RHEOCHAOS_BENCH_LAPACK)
  target_link_libraries(bench_ode PRIVATE LAPACK::LAPACK)
endif()
add_executable(bench_spectrum bench_spectrum.cpp)
target_link_libraries(bench_spectrum PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
# λ₁ of the model to the issue's 5 % / 0.005 targets; the validation systems.
add_executable(bench_lyapunov bench_lyapunov.cpp)
target_link_libraries(bench_lyapunov PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
# Cost per step against the grid size as a CSV (instructions by perf_event_open; Linux).
add_executable(bench_pde_cost bench_pde_cost.cpp)
target_link_libraries(bench_pde_cost PRIVATE rheochaos::rheochaos)
# Accuracy per cost (limit cycle, growth rate, long-time statistics) as a CSV.
add_executable(bench_pde_accuracy bench_pde_accuracy.cpp)
target_link_libraries(bench_pde_accuracy PRIVATE rheochaos::rheochaos)
# A small sweep on 1 and 2 threads (speed-up of the dynamic scheduler).
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
