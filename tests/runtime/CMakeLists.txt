# The runtime's mechanics with small actor kinds defined in the test.
find_package(HDF5 REQUIRED COMPONENTS C)
scn_add_test(test_runtime SOURCES test_runtime.cpp DEPS scn_test_scratch scn::scn_runtime scn::scn_io nlohmann_json::nlohmann_json HDF5::HDF5)
# The paper's examples with the shipped plug-ins, linked statically.
scn_add_test(test_examples SOURCES test_examples.cpp
  DEPS scn_test_shipped nlohmann_json::nlohmann_json)
# The run spec, observables through their declarations, results (defects of the first landing).
scn_add_test(test_run_spec SOURCES test_run_spec.cpp
  DEPS scn_test_shipped nlohmann_json::nlohmann_json)
# The statics before the dynamics, with the shipped plug-ins.
scn_add_test(test_runtime_statics SOURCES test_statics.cpp
  DEPS scn_test_shipped nlohmann_json::nlohmann_json)
