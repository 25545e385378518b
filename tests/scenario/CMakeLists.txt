scn_add_test(test_scenario SOURCES test_models.cpp DEPS scn::scn_scenario)
