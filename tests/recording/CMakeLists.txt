rheochaos_add_test(test_recording unit test_pde_recording.cpp test_lammps_fit_input.cpp)
target_include_directories(test_recording PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
