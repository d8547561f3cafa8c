add_subdirectory(rheochaos)
