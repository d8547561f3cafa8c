# Validation helpers and small value types every module uses; the generated version header.
rheochaos_add_module(base SOURCES validation.cpp statistics.cpp hash.cpp drive.cpp sampling.cpp
                            ${RHEOCHAOS_GIT_DESCRIBE_SOURCE})
add_dependencies(rheochaos_base rheochaos_git_describe)
target_include_directories(rheochaos_base PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
