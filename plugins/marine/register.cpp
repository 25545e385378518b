// Entry point of the marine plug-in: hydrostatic.
#include <scn/plugin/export.hpp>

#include "modules.hpp"

SCN_PLUGIN_REGISTER(registrar) { registrar.add_force(scn::plugins::make_hydrostatic_module()); }
