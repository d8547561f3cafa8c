# Tests at named levels (ctest -L unit|integration|convergence|validation).
include(GoogleTest)

add_library(rheochaos_test_support INTERFACE)
target_include_directories(rheochaos_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(rheochaos_test_support INTERFACE
  RHEOCHAOS_CLI_PATH="$<TARGET_FILE:rheochaos_cli>"
  RHEOCHAOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One precompiled <gtest/gtest.h> for every test executable: parsing it costs 1.4 s per file
# under the sanitizers' flags, and there are ~90 test files in each of CI's two full builds.
# The host has exactly the test executables' flags, so that they can reuse its PCH.
add_library(rheochaos_test_pch OBJECT support/pch_host.cpp)
target_link_libraries(rheochaos_test_pch PRIVATE rheochaos::rheochaos rheochaos_test_support GTest::gtest_main
                                                 rheochaos_warnings)
if(RHEOCHAOS_SANITIZE)
  target_compile_options(rheochaos_test_pch PRIVATE -O0)
endif()
target_precompile_headers(rheochaos_test_pch PRIVATE <gtest/gtest.h>)

# rheochaos_add_test(NAME LABEL source...)
function(rheochaos_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rheochaos::rheochaos rheochaos_test_support GTest::gtest_main
                                        rheochaos_warnings)
  target_precompile_headers(${name} REUSE_FROM rheochaos_test_pch)
  if(RHEOCHAOS_SANITIZE)
    # The tests' own code unoptimised under the sanitizers (the library keeps its -O1): the
    # tests compile in 0.5–0.84 of the time (gtest and nlohmann::json templates; 5 files
    # measured). With the CLI commands also at -O0 (apps/rheochaos/CMakeLists.txt) the fresh-clone
    # CI run of 2026-12-24 took 1521 s against 1605 s: ASan build 629 → 527 s, ASan tests
    # 216 → 255 s (summed test times 390 → 463 s, most of it the CLI robustness tests).
    target_compile_options(${name} PRIVATE -O0)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(numerics)
add_subdirectory(ode)
add_subdirectory(stability)
add_subdirectory(integration)
add_subdirectory(io)
add_subdirectory(dem)
add_subdirectory(pde)
add_subdirectory(recording)
add_subdirectory(analysis)
add_subdirectory(fit)
add_subdirectory(sweep)
add_subdirectory(options)
add_subdirectory(threads)
add_subdirectory(layering)
