rheochaos_add_test(test_cli integration test_cli.cpp)
add_dependencies(test_cli rheochaos_cli)
