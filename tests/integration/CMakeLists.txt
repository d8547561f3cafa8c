rheochaos_add_test(test_cli integration test_cli.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_cli rheochaos_cli)
