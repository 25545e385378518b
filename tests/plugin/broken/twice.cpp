// Registers one kind twice.
#include <scn/plugin/export.hpp>

#include "dummy_kind.hpp"

SCN_PLUGIN_REGISTER(registrar) {
  registrar.add_actor(std::make_unique<scn::test::DummyKind>("tug"));
  registrar.add_actor(std::make_unique<scn::test::DummyKind>("tug"));
}
