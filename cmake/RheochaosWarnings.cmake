# Warning set applied to rheochaos' own targets (not to dependencies).
add_library(rheochaos_warnings INTERFACE)
target_compile_options(rheochaos_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                  -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                  -Wconversion -Wno-sign-conversion -Wdouble-promotion>)
