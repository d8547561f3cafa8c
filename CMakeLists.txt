cmake_minimum_required(VERSION 3.25)
project(rheochaos VERSION 0.2.0 LANGUAGES C CXX
        DESCRIPTION "Hydrodynamic model and DEM of frictional granular flow: rheological chaos"
        HOMEPAGE_URL "https://github.com/rheochaos/rheochaos")

# Settings that only a top-level build may make; embedded with add_subdirectory, the parent
# project keeps its own build type, output directories and flags.
set(RHEOCHAOS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
if(RHEOCHAOS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

option(RHEOCHAOS_BUILD_TESTS "Build the test suite" ${RHEOCHAOS_TOP_LEVEL})
option(RHEOCHAOS_BUILD_BENCHMARKS "Build the benchmarks" ${RHEOCHAOS_TOP_LEVEL})
option(RHEOCHAOS_BUILD_APPS "Build the rheochaos command-line tool" ${RHEOCHAOS_TOP_LEVEL})
option(RHEOCHAOS_INSTALL "Generate install rules and the exported CMake package" ${RHEOCHAOS_TOP_LEVEL})
option(RHEOCHAOS_BUILD_PYTHON "Build the rheochaos Python module (pybind11)" ${RHEOCHAOS_TOP_LEVEL})
set(RHEOCHAOS_SANITIZE "" CACHE STRING
    "Sanitizers for rheochaos' own targets: empty, 'address' (ASan + UBSan) or 'thread' (TSan)")
set_property(CACHE RHEOCHAOS_SANITIZE PROPERTY STRINGS "" address thread)

# ---- dependencies: Debian 12 packages only (scripts/setup.sh installs them) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(FFTW3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
find_package(OpenMP)
# MPI (Debian's Open MPI) for the sweep's MPI driver; without it sweeps run on threads only.
option(RHEOCHAOS_WITH_MPI "Build the sweep's MPI driver when MPI is found" ON)
set(RHEOCHAOS_HAVE_MPI OFF)
if(RHEOCHAOS_WITH_MPI)
  # The CXX component (the C API through the C++ compiler wrapper's flags), so that neither this
  # build nor a find_package(rheochaos) consumer needs the C language enabled.
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(RHEOCHAOS_HAVE_MPI ON)
  endif()
endif()
find_package(nlohmann_json 3.10 REQUIRED)  # the reports module's JSON (CLI and Python)
find_package(tomlplusplus REQUIRED)  # the options module's config files and stored options
if(RHEOCHAOS_BUILD_APPS OR RHEOCHAOS_BUILD_TESTS)
  find_package(CLI11 REQUIRED)
endif()

include(GNUInstallDirs)
include(RheochaosWarnings)
include(RheochaosModules)

# ---- version information recorded in every output file ----
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/rheochaos/version.hpp @ONLY)
# The commit is read at build time (a configure-time value goes stale with every commit built
# in the same directory); the script also runs now, so the source exists when targets are made.
set(RHEOCHAOS_GIT_DESCRIBE_SOURCE ${PROJECT_BINARY_DIR}/generated/git_describe.cpp)
set(rheochaos_git_describe_command ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DIN=${PROJECT_SOURCE_DIR}/cmake/git_describe.cpp.in -DOUT=${RHEOCHAOS_GIT_DESCRIBE_SOURCE}
    -P ${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake)
execute_process(COMMAND ${rheochaos_git_describe_command})
add_custom_target(rheochaos_git_describe COMMAND ${rheochaos_git_describe_command}
                  BYPRODUCTS ${RHEOCHAOS_GIT_DESCRIBE_SOURCE} VERBATIM)

add_subdirectory(src)
rheochaos_check_layering()
if(RHEOCHAOS_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(RHEOCHAOS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RHEOCHAOS_BUILD_PYTHON)
  # Debian's interpreter, which has NumPy, even when another python3 comes first on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  add_subdirectory(python)
endif()
if(RHEOCHAOS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(RHEOCHAOS_INSTALL)
  include(RheochaosInstall)
endif()
