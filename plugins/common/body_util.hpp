#pragma once
// Small kinematic helpers shared by the shipped plug-ins.
#include <array>
#include <string>

#include <scn/mbd/world.hpp>
#include <scn/plugin/api.hpp>

namespace scn::plugins {

inline mbd::Vec3 to_vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/// Centre of mass of a body in its user frame (m).
inline mbd::Vec3 com_user(const mbd::World& w, mbd::BodyRef b) {
  if (b.is_ground()) return mbd::Vec3::Zero();
  const mbd::Model& m = w.model(b.multibody);
  const mbd::Placement& P = m.internal_in_user(b.body);
  return P.rotation * m.com_internal(b.body) + P.position;
}

/// Angular velocity of a body in world axes (rad/s), from the last evaluation.
inline mbd::Vec3 angular_velocity(const mbd::World& w, mbd::BodyRef b) {
  if (b.is_ground()) return mbd::Vec3::Zero();
  const mbd::Data& d = w.data(b.multibody);
  return d.R[static_cast<std::size_t>(b.body)] * d.v[static_cast<std::size_t>(b.body)].head<3>();
}

/// A body target, or a SettingError naming the kind.
inline mbd::BodyRef require_body(const plugin::Target& t, const std::string& who) {
  if (t.kind != plugin::TargetKind::body || t.body.is_ground())
    throw plugin::SettingError(who + " needs a body target, got '" + t.name + "'");
  return t.body;
}

}  // namespace scn::plugins
