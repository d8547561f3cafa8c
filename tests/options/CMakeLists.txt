rheochaos_add_test(test_options unit test_option_table.cpp test_requests.cpp)
