# The runtime: compiles a checked document (dsl IR) into a plain run spec, builds the plant
# and the scenario's DEVS model from it, runs them and writes the results (engine/io).
# compile.cpp is the only file that reads the language's types.
scn_add_library(scn_runtime
  SOURCES src/compile.cpp src/plant.cpp src/observables.cpp src/host.cpp src/divergence.cpp src/run.cpp src/statics_step.cpp src/step_check.cpp
          src/verdict.cpp src/verdict_json.cpp src/clearance.cpp
  DEPS scn::scn_dsl scn::env scn::scn_scenario scn::scn_solve scn::scn_mbd scn::plugin_api
  PRIVATE_DEPS scn::scn_io scn::scn_plugin nlohmann_json::nlohmann_json)
# GCC 12 reports false maybe-uninitialized inside Eigen's AVX-512 kernels (EigenSolver) at -O3 -march=native.
set_source_files_properties(src/step_check.cpp PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
