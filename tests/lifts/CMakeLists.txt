# The crane and rigging library and the paper's applications (section 5.2), with the shipped
# plug-ins linked statically: statics of the rigs against hand computations, the turnover.
scn_add_test(test_lifts SOURCES test_lifts.cpp
  DEPS scn_test_scratch scn::scn_runtime scn_plugin scn_actors_static scn_forces_static nlohmann_json::nlohmann_json)
