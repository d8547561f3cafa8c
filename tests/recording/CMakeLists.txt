rheochaos_add_test(test_recording unit test_pde_recording.cpp)
target_include_directories(test_recording PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
