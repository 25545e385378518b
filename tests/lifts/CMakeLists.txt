# The crane and rigging library and the paper's applications (section 5.2), with the shipped
# plug-ins linked statically: statics of the rigs against hand computations, the turnover.
scn_add_test(test_lifts SOURCES test_lifts.cpp
  DEPS scn_test_shipped nlohmann_json::nlohmann_json)
# Section 5.3: the floating crane's statics and the tandem lift (one run of the example, and a
# second for determinism).
scn_add_test(test_tandem SOURCES test_tandem.cpp DEPS scn_test_shipped)
