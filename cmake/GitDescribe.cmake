# Script mode (cmake -P), run at every build: writes OUT from IN with the source tree's
# `git describe`, so every output file records the commit it was built from, not the one the
# build directory was configured at. configure_file leaves OUT untouched when the text is the
# same, so an unchanged tree recompiles nothing.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE RHEOCHAOS_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT RHEOCHAOS_GIT_DESCRIBE)
  set(RHEOCHAOS_GIT_DESCRIBE "unknown")
endif()
configure_file(${IN} ${OUT} @ONLY)
