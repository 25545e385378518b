# The runtime: compiles a checked document (dsl IR) into the World and the scenario's DEVS
# model, runs it and writes the results. The only layer that knows both dsl/ and engine/.
find_package(HDF5 REQUIRED COMPONENTS C)
scn_add_library(scn_runtime SOURCES src/simulation.cpp src/hdf5_writer.cpp
  DEPS scn::scn_dsl scn::env scn::scn_scenario scn::scn_solve scn::scn_mbd scn::plugin_api
  PRIVATE_DEPS nlohmann_json::nlohmann_json HDF5::HDF5)
