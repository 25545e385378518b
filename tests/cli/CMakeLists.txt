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
