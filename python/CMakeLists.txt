# The rheochaos Python module: a pybind11 extension rheochaos._core over the library and the
# pure-Python package python/rheochaos/ that names its functions like the CLI's commands.
# Built into ${PROJECT_BINARY_DIR}/python/rheochaos (import with PYTHONPATH=build/python) and
# installed into Debian's python3 site directory under the install prefix.
pybind11_add_module(rheochaos_python NO_EXTRAS  # no LTO: its serial-LTRANS warning, and no gain here
  module/module.cpp
  module/json_to_python.cpp
  module/bind_model.cpp
  module/bind_stability.cpp
  module/bind_spectrum.cpp
  module/run_spec.cpp
  module/bind_integrate.cpp
  module/bind_analysis.cpp
  module/bind_fit.cpp
  module/bind_dem.cpp
  module/bind_collision.cpp
  module/bind_dem_snapshots.cpp
  module/bind_sweep.cpp)
set_target_properties(rheochaos_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/rheochaos)
target_link_libraries(rheochaos_python PRIVATE rheochaos::rheochaos rheochaos_warnings)
if(RHEOCHAOS_SANITIZE)
  # Sanitizer builds do not run the Python tests (see python.pytest below), so they need not
  # compile the extension either: the pybind11 sources are the slowest to build in CI.
  set_target_properties(rheochaos_python PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

# The pure-Python parts, beside the extension: the package and the plotting scripts (which the
# notebooks import as rheochaos_plot), so PYTHONPATH=build/python finds both.
file(GLOB rheochaos_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rheochaos/*.py)
file(GLOB rheochaos_plot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rheochaos_plot/*.py)
set(copied)
foreach(source IN LISTS rheochaos_python_sources rheochaos_plot_sources)
  get_filename_component(name ${source} NAME)
  get_filename_component(package ${source} DIRECTORY)
  get_filename_component(package ${package} NAME)
  set(target_file ${PROJECT_BINARY_DIR}/python/${package}/${name})
  add_custom_command(OUTPUT ${target_file} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${target_file}
                     DEPENDS ${source} COMMENT "python: ${package}/${name}")
  list(APPEND copied ${target_file})
endforeach()
add_custom_target(rheochaos_python_package ALL DEPENDS ${copied})
add_dependencies(rheochaos_python rheochaos_python_package)

if(RHEOCHAOS_INSTALL)
  # Debian's python3 looks in <prefix>/lib/python3/dist-packages.
  set(RHEOCHAOS_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
      "Where cmake --install puts the rheochaos Python package, relative to the prefix")
  install(TARGETS rheochaos_python LIBRARY DESTINATION ${RHEOCHAOS_PYTHON_INSTALL_DIR}/rheochaos)
  install(FILES ${rheochaos_python_sources} DESTINATION ${RHEOCHAOS_PYTHON_INSTALL_DIR}/rheochaos)
  install(FILES ${rheochaos_plot_sources} DESTINATION ${RHEOCHAOS_PYTHON_INSTALL_DIR}/rheochaos_plot)
endif()

if(RHEOCHAOS_BUILD_TESTS AND RHEOCHAOS_BUILD_APPS)
  # pytest (Debian's python3-pytest) from CTest; the tests compare against the CLI's --json.
  set(python_test_environment
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "RHEOCHAOS_CLI=$<TARGET_FILE:rheochaos_cli>"
    "PYTHONDONTWRITEBYTECODE=1")
  if(RHEOCHAOS_SANITIZE)
    # With the ASan runtime preloaded into Debian's uninstrumented python3, the first C++
    # exception the extension turns into ValueError aborts the interpreter (no sanitizer report;
    # seen 2026-12-20, cause not yet found). The Release build runs the Python tests.
    add_test(NAME python.pytest COMMAND ${CMAKE_COMMAND} -E echo
             "skipped: the Python tests run in the Release build only (python3 aborts on the first C++ exception with the ${RHEOCHAOS_SANITIZE} sanitizer runtime preloaded; see python/CMakeLists.txt)")
    set_tests_properties(python.pytest PROPERTIES LABELS integration SKIP_REGULAR_EXPRESSION "skipped:")
  else()
    add_test(NAME python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.pytest PROPERTIES LABELS integration ENVIRONMENT "${python_test_environment}")
  endif()
  # Every notebook of notebooks-export/, executed at reduced size so that none rots.
  file(GLOB notebook_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/notebooks-export/[0-9][0-9]_*.py)
  foreach(source IN LISTS notebook_sources)
    get_filename_component(name ${source} NAME_WE)
    if(RHEOCHAOS_SANITIZE)
      # Like python.pytest: the notebooks run the extension in Debian's uninstrumented python3.
      add_test(NAME notebook.${name} COMMAND ${CMAKE_COMMAND} -E echo
               "skipped: notebooks run in the Release build only (the extension in an uninstrumented python3 under the ${RHEOCHAOS_SANITIZE} sanitizer; see python.pytest)")
      set_tests_properties(notebook.${name} PROPERTIES LABELS integration SKIP_REGULAR_EXPRESSION "skipped:")
    else()
      add_test(NAME notebook.${name}
               COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/notebooks.py --size small
                       --scratch ${CMAKE_CURRENT_BINARY_DIR}/notebooks ${name})
      set_tests_properties(notebook.${name} PROPERTIES LABELS integration ENVIRONMENT "${python_test_environment}")
    endif()
  endforeach()
endif()
