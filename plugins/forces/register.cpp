// Entry point of the force-module plug-in: gravity, damper, contact, spring_damper, support.
#include <scn/plugin/export.hpp>

#include "modules.hpp"

SCN_PLUGIN_REGISTER(registrar) {
  registrar.add_force(scn::plugins::make_gravity_module());
  registrar.add_force(scn::plugins::make_damper_module());
  registrar.add_force(scn::plugins::make_contact_module());
  registrar.add_force(scn::plugins::make_spring_damper_module());
  registrar.add_force(scn::plugins::make_support_module());
}
