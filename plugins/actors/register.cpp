// Entry point of the actor-kind plug-in: joint, wire, body, normal.
#include <scn/plugin/export.hpp>

#include "kinds.hpp"

SCN_PLUGIN_REGISTER(registrar) {
  registrar.add_actor(scn::plugins::make_joint_kind());
  registrar.add_actor(scn::plugins::make_wire_kind());
  registrar.add_actor(scn::plugins::make_body_kind());
  registrar.add_actor(scn::plugins::make_normal_kind());
}
