# cmake --install: the libraries (one per module, plus the umbrella rheochaos::rheochaos), the
# public headers, the command-line tool, an exported CMake package (find_package(rheochaos))
# and a pkg-config file.
include(CMakePackageConfigHelpers)
set(RHEOCHAOS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rheochaos)

get_property(rheochaos_modules GLOBAL PROPERTY RHEOCHAOS_MODULES)
set(rheochaos_module_targets "")
foreach(name IN LISTS rheochaos_modules)
  list(APPEND rheochaos_module_targets rheochaos_${name})
endforeach()
install(TARGETS ${rheochaos_module_targets} rheochaos EXPORT rheochaosTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/rheochaos DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/rheochaos/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rheochaos)
if(TARGET rheochaos_cli)
  install(TARGETS rheochaos_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT rheochaosTargets NAMESPACE rheochaos:: DESTINATION ${RHEOCHAOS_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/package/rheochaosConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/rheochaosConfig.cmake INSTALL_DESTINATION ${RHEOCHAOS_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/rheochaosConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/rheochaosConfig.cmake
              ${PROJECT_BINARY_DIR}/package/rheochaosConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindFFTW3.cmake
        DESTINATION ${RHEOCHAOS_CMAKE_DIR})

# pkg-config: static libraries, so the dependencies go in Libs too, modules in link order
# (dependants first).
set(rheochaos_pc_libs "")
list(REVERSE rheochaos_modules)
foreach(name IN LISTS rheochaos_modules)
  string(APPEND rheochaos_pc_libs " -lrheochaos_${name}")
endforeach()
# Relocatable: the prefix is found from where the .pc file lies (CMAKE_INSTALL_LIBDIR may be
# lib or lib/<multiarch>).
file(RELATIVE_PATH rheochaos_pc_to_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
set(rheochaos_pc_mpi "")
if(RHEOCHAOS_HAVE_MPI)
  set(rheochaos_pc_mpi " ompi-c")  # the sweep module's MPI driver (Debian's Open MPI)
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/package/rheochaos.pc.in
               ${PROJECT_BINARY_DIR}/package/rheochaos.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/rheochaos.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
