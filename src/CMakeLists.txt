# One library, one folder per module; each module lists its own sources in its CMakeLists.txt.
add_library(rheochaos)
add_library(rheochaos::rheochaos ALIAS rheochaos)
target_include_directories(rheochaos PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_compile_features(rheochaos PUBLIC cxx_std_20)
# Eigen appears in public headers (discrete spectra return Eigen vectors); the C libraries
# (GSL, SUNDIALS, FFTW, HDF5) are private: their handles never reach include/.
target_link_libraries(rheochaos
  PUBLIC Eigen3::Eigen
  PRIVATE GSL::gsl rheochaos_warnings)
set_target_properties(rheochaos PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(model)
add_subdirectory(numerics)
add_subdirectory(analysis)
add_subdirectory(io)
add_subdirectory(dem)
add_subdirectory(pde)
