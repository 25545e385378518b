# The `scn` executable run as a user runs it: exit codes, option order, machine output,
# hostile input (pipes, devices, folders, bytes that are not UTF-8), signals.
scn_add_test(cli_tests
  SOURCES cli_test.cpp robustness_test.cpp
  DEPS scn::scn_dsl nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/dsl)
if(TARGET scn)
  target_compile_definitions(cli_tests PRIVATE SCN_CLI_PATH="$<TARGET_FILE:scn>")
  add_dependencies(cli_tests scn)
endif()

# The first 20 s of every shipped example through the CLI (exit 0, results written). Under
# the sanitizers this is what runs of the examples (the whole runs are release-only there:
# tests/support/include/scn_test/results.hpp).
if(TARGET scn)
  file(GLOB scn_examples RELATIVE "${PROJECT_SOURCE_DIR}/examples" CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/examples/*.scn")
  foreach(example IN LISTS scn_examples)
    get_filename_component(stem "${example}" NAME_WE)
    add_test(NAME example_start.${stem}
             COMMAND scn run "${PROJECT_SOURCE_DIR}/examples/${example}" --until 20 -q
                     -o "${CMAKE_CURRENT_BINARY_DIR}/example_start/${stem}")
  endforeach()
endif()
