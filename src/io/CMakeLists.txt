target_sources(rheochaos PRIVATE
  csv_writer.cpp
  numeric_table.cpp
  attributes.cpp
  hdf5_handles.cpp
  hdf5_field_writer.cpp
  hdf5_map_writer.cpp
  checkpoint.cpp
  time_series_writer.cpp
  progress_bar.cpp)
# HDF5 (Debian's serial build: headers in /usr/include/hdf5/serial), FFTW and SUNDIALS (for
# their version strings) are private to the library.
target_include_directories(rheochaos SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(rheochaos PRIVATE ${HDF5_C_LIBRARIES} FFTW3::fftw3)
target_compile_definitions(rheochaos PRIVATE ${HDF5_C_DEFINITIONS})
