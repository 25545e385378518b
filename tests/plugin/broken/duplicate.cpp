// Registers `joint`, which the shipped scn_actors plug-in registers as well.
#include <scn/plugin/export.hpp>

#include "dummy_kind.hpp"

SCN_PLUGIN_REGISTER(registrar) { registrar.add_actor(std::make_unique<scn::test::DummyKind>("joint")); }
