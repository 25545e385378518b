# The shared environment (engine services behind plugin::Environment): the wind field
# (src/wind.cpp) and the sea's wave field; build_environment() assembles both from the specs.
scn_add_library(scn_env
  SOURCES src/wind.cpp
  DEPS scn::plugin_api)
