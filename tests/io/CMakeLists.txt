rheochaos_add_test(test_io unit
  test_hdf5_field_writer.cpp test_checkpoint.cpp test_time_series_writer.cpp test_progress_bar.cpp
  test_run_directory.cpp test_series_file.cpp test_row_log.cpp)
# Reads files written by the library back with Debian's h5py (skipped if h5py is missing).
rheochaos_add_test(test_io_h5py integration test_h5py_readback.cpp)
# 2D map files (Hdf5MapWriter), with an h5py read-back (skipped if h5py is missing).
rheochaos_add_test(test_io_maps unit test_hdf5_map_writer.cpp)
# test_io rewrites a field file into format version 1 with the HDF5 C API.
target_link_libraries(test_io PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(test_io SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(test_io PRIVATE ${HDF5_C_DEFINITIONS})
