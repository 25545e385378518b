#pragma once
// Registry with the marine and force plug-ins (static builds), settings and one-body worlds.
#include <memory>
#include <string>

#include <scn/mbd/forces.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/registry.hpp>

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

inline plugin::Settings::Value num(double v) {
  plugin::Settings::Value x;
  x.number = v;
  return x;
}
inline plugin::Settings::Value vec3(double a, double b, double c) {
  plugin::Settings::Value x;
  x.kind = plugin::ValueKind::vector3;
  x.vector = {a, b, c};
  return x;
}
inline plugin::Settings::Value word(std::string w) {
  plugin::Settings::Value x;
  x.kind = plugin::ValueKind::symbol;
  x.text = std::move(w);
  return x;
}
inline plugin::Settings::Value point(mbd::BodyRef b, const mbd::Vec3& p) {
  plugin::Settings::Value x;
  x.kind = plugin::ValueKind::reference;
  x.point.body = b;
  x.point.position = {p.x(), p.y(), p.z()};
  x.body = b;
  x.text = "B.p";
  return x;
}
inline plugin::Target body_target(mbd::BodyRef b) {
  plugin::Target t;
  t.kind = plugin::TargetKind::body;
  t.body = b;
  t.name = "B";
  return t;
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
