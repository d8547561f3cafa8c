# Everything that touches files: CSV and HDF5 writers/readers, checkpoints, progress bar.
# HDF5 (Debian's serial build: headers in /usr/include/hdf5/serial) and FFTW (version string)
# stay private.
rheochaos_add_module(io DEPENDS base
  SOURCES csv_writer.cpp numeric_table.cpp flow_curve_reader.cpp attributes.cpp hdf5_handles.cpp
          hdf5_series.cpp hdf5_field_writer.cpp hdf5_map_writer.cpp checkpoint.cpp time_series_writer.cpp
          run_directory.cpp numeric_attributes.cpp profile_file.cpp series_file.cpp output_directory.cpp
          progress_bar.cpp row_log.cpp
  PRIVATE_LIBS ${HDF5_C_LIBRARIES} FFTW3::fftw3)
target_include_directories(rheochaos_io SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(rheochaos_io PRIVATE ${HDF5_C_DEFINITIONS})
