// Registers a kind whose create() throws, and a module that rejects its settings.
#include <scn/plugin/export.hpp>

#include "dummy_kind.hpp"

SCN_PLUGIN_REGISTER(registrar) {
  registrar.add_actor(std::make_unique<scn::test::DummyKind>("thrower", true));
  registrar.add_force(std::make_unique<scn::test::ThrowingModule>());
}
