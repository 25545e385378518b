scn_add_test(test_runtime SOURCES test_runtime.cpp DEPS scn::scn_runtime nlohmann_json::nlohmann_json)
