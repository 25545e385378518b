scn_add_test(dsl_tests
  SOURCES units_test.cpp lint_test.cpp language_test.cpp plan_test.cpp cli_test.cpp
  DEPS scn::scn_dsl nlohmann_json::nlohmann_json)
# The CLI tests run the real executable.
if(TARGET scn)
  target_compile_definitions(dsl_tests PRIVATE SCN_CLI_PATH="$<TARGET_FILE:scn>")
  add_dependencies(dsl_tests scn)
endif()
