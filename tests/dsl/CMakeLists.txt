scn_add_test(dsl_tests
  SOURCES units_test.cpp lint_test.cpp language_test.cpp plan_test.cpp robustness_test.cpp
  DEPS scn::scn_dsl nlohmann_json::nlohmann_json)
