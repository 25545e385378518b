#pragma once
// Registry with the marine and force plug-ins (static builds), settings and one-body worlds.
#include <memory>
#include <string>

#include <scn/mbd/forces.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/registry.hpp>

#include "scn_test/settings.hpp"

SCN_PLUGIN_DECLARE_STATIC(scn_marine);
SCN_PLUGIN_DECLARE_STATIC(scn_forces);

namespace scn::test {

inline plugin::Registry& marine_registry() {
  static plugin::Registry r = [] {
    plugin::Registry reg;
    reg.add_static("scn_marine", SCN_PLUGIN_STATIC_ENTRY(scn_marine));
    reg.add_static("scn_forces", SCN_PLUGIN_STATIC_ENTRY(scn_forces));
    return reg;
  }();
  return r;
}


/// One body "B" on a joint of the given type from the world origin; inertia diag(I).
inline mbd::MultibodySpec single_body(mbd::JointType type, const mbd::Vec3& axis, double mass, const mbd::Vec3& I,
                                      mbd::Shape shape = {}) {
  mbd::MultibodySpec s;
  s.name = "m";
  mbd::BodySpec b;
  b.name = "B";
  b.mass = mass;
  b.inertia = I.asDiagonal();
  b.shape = shape;
  s.bodies.push_back(b);
  mbd::JointSpec j;
  j.name = "J";
  j.type = type;
  j.parent = "world";
  j.child = "B";
  j.axis = axis;
  s.joints.push_back(j);
  return s;
}

}  // namespace scn::test
