#pragma once
// Plug-in settings and targets as the runtime builds them from a script, for tests that
// create actors and force modules directly: `s.set("rate", num(0.1))`.
#include <string>
#include <utility>

#include <scn/mbd/world.hpp>
#include <scn/plugin/api.hpp>

namespace scn::test {

inline plugin::Settings::Value num(double v) {
  plugin::Settings::Value x;
  x.number = v;
  return x;
}
/// A word: `hull = shape`, `mode = servo`.
inline plugin::Settings::Value sym(std::string text) {
  plugin::Settings::Value x;
  x.kind = plugin::ValueKind::symbol;
  x.text = std::move(text);
  return x;
}
inline plugin::Settings::Value vec(const mbd::Vec3& v) {
  plugin::Settings::Value x;
  x.kind = plugin::ValueKind::vector3;
  x.vector = {v.x(), v.y(), v.z()};
  return x;
}
/// Body.point: a point of body b at p (its user frame).
inline plugin::Settings::Value point(mbd::BodyRef b, const mbd::Vec3& p, std::string text = "B.p") {
  plugin::Settings::Value x;
  x.kind = plugin::ValueKind::reference;
  x.point.body = b;
  x.point.position = {p.x(), p.y(), p.z()};
  x.body = b;
  x.text = std::move(text);
  return x;
}
inline plugin::Settings::Value body_ref(mbd::BodyRef b, std::string text) {
  plugin::Settings::Value x;
  x.kind = plugin::ValueKind::reference;
  x.body = b;
  x.text = std::move(text);
  return x;
}
inline plugin::Target body_target(mbd::BodyRef b, std::string name = "B") {
  plugin::Target t;
  t.kind = plugin::TargetKind::body;
  t.body = b;
  t.name = std::move(name);
  return t;
}
/// Joint 0 of multibody 0, named J1.
inline plugin::Target joint_target() {
  plugin::Target t;
  t.kind = plugin::TargetKind::joint;
  t.multibody = 0;
  t.joint = 0;
  t.name = "J1";
  return t;
}

}  // namespace scn::test
