# The runtime: compiles a checked document (dsl IR) into a plain run spec, builds the plant
# and the scenario's DEVS model from it, runs them and writes the results (engine/io).
# compile.cpp is the only file that reads the language's types.
scn_add_library(scn_runtime
  SOURCES src/compile.cpp src/plant.cpp src/observables.cpp src/host.cpp src/run.cpp src/statics_step.cpp
  DEPS scn::scn_dsl scn::scn_scenario scn::scn_solve scn::scn_mbd scn::plugin_api
  PRIVATE_DEPS scn::scn_io scn::scn_plugin nlohmann_json::nlohmann_json)
# The environment's plain specs (engine/env) are part of the run spec.
target_include_directories(scn_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine/env/include>)
