add_executable(bench_analysis bench_analysis.cpp)
target_link_libraries(bench_analysis PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE rheochaos::rheochaos benchmark::benchmark_main)
