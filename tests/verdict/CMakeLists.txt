# The lift-plan verdict: each check on a scenario built to pass and one built to fail, against
# closed forms; the language's capacity settings; the exit codes of `scn run`.
scn_add_test(test_verdict SOURCES test_verdict.cpp
  DEPS scn_test_shipped nlohmann_json::nlohmann_json)
if(TARGET scn)
  target_compile_definitions(test_verdict PRIVATE SCN_CLI_PATH="$<TARGET_FILE:scn>")
  add_dependencies(test_verdict scn)
endif()
