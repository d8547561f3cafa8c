# The commands as a library (the CLI robustness test calls run_cli in-process), main() apart.
add_library(rheochaos_cli_commands STATIC
  run_cli.cpp cli_support.cpp stop_signals.cpp
  command_flowcurve.cpp command_stability.cpp command_phase_diagram.cpp command_dem.cpp command_integrate.cpp
  command_spectrum.cpp command_lyapunov.cpp command_classify.cpp
  command_fit.cpp command_sweep.cpp)
target_include_directories(rheochaos_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rheochaos_cli_commands
  PUBLIC rheochaos::rheochaos CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE rheochaos_warnings)
add_executable(rheochaos_cli main.cpp)
set_target_properties(rheochaos_cli PROPERTIES OUTPUT_NAME rheochaos)
target_link_libraries(rheochaos_cli PRIVATE rheochaos_cli_commands rheochaos_warnings)
if(RHEOCHAOS_SANITIZE)
  # As the tests (tests/CMakeLists.txt): the commands parse options and print (CLI11 and
  # nlohmann::json templates), the library under them keeps -O1. They compile in 0.58–0.68 of
  # the time; the in-process robustness tests, which build the whole command tree for every bad
  # value, run ~55 s longer in sum — net, the CI run was still 84 s shorter (tests/CMakeLists.txt).
  target_compile_options(rheochaos_cli_commands PRIVATE -O0)
  target_compile_options(rheochaos_cli PRIVATE -O0)
endif()
