#pragma once
// The observables every joint, wire and body has, whatever acts on it: declared here once,
// with their dimensions. The language checks names and dimensions against this table (plus
// the observables that force modules and actor kinds declare in their manifests), and the
// runtime reads each through its `Quantity` — so lint and run cannot disagree.
//
// Values are SI. Joint coordinates: rad for revolute joints, m for prismatic ones
// (`per_coordinate` multiplies the dimension by the coordinate's). A joint's effort is the
// generalized force its drive applies (N·m about a revolute axis, N along a prismatic one).
// Utilisations are |value| / capacity (above 1 the capacity is exceeded).
// A wire's `slack` is 1 while it carries no force (a spring in compression is not slack).
#include <cstdint>
#include <vector>

#include "scn/plugin/manifest.hpp"

namespace scn::plugin {

enum class Quantity : std::uint8_t {
  joint_angle, joint_position, joint_rate, joint_torque, joint_force, joint_torque_utilisation,
  wire_length, wire_span, wire_tension, wire_tension_per_part, wire_rate, wire_elongation, wire_slack,
  wire_line_speed, wire_line_pull, wire_line_pull_utilisation,
  body_x, body_y, body_z, body_roll, body_pitch, body_yaw, body_speed,
};

struct IntrinsicObservable {
  TargetKind target;
  Quantity quantity;
  ObservableSpec spec;
};

/// The intrinsic observables, in a fixed order (the order of the recorded columns).
inline const std::vector<IntrinsicObservable>& intrinsic_observables() {
  namespace d = dim;
  using Q = Quantity;
  using T = TargetKind;
  static const std::vector<IntrinsicObservable> table = {
      {T::joint, Q::joint_angle, {"angle", d::angle, false, "revolute joint angle"}},
      {T::joint, Q::joint_position, {"position", d::none, true, "joint coordinate"}},
      {T::joint, Q::joint_rate, {"rate", d::time.pow(-1), true, "joint coordinate rate"}},
      {T::joint, Q::joint_torque, {"torque", d::torque, false, "drive effort about a revolute axis"}},
      {T::joint, Q::joint_force, {"force", d::force, false, "drive effort along a prismatic axis"}},
      {T::joint, Q::joint_torque_utilisation,
       {"torque_utilisation", d::none, false, "|effort| / max_torque (or max_force); 0 without a capacity"}},
      {T::wire, Q::wire_length, {"length", d::length, false, "unstretched length of one part (winch-controlled)"}},
      {T::wire, Q::wire_span, {"span", d::length, false, "distance between the end points"}},
      {T::wire, Q::wire_tension, {"tension", d::force, false, "total axial force over all parts"}},
      {T::wire, Q::wire_tension_per_part, {"tension_per_part", d::force, false, "axial force in one part"}},
      {T::wire, Q::wire_rate, {"rate", d::velocity, false, "pay-out rate of the unstretched length"}},
      {T::wire, Q::wire_elongation, {"elongation", d::length, false, "span minus unstretched length"}},
      {T::wire, Q::wire_slack, {"slack", d::none, false, "1 while the wire carries no force, else 0"}},
      {T::wire, Q::wire_line_speed, {"line_speed", d::velocity, false, "drum line speed, parts × rate"}},
      {T::wire, Q::wire_line_pull,
       {"line_pull", d::force, false, "lead-line pull at the drum, tension / (parts · reeving efficiency)"}},
      {T::wire, Q::wire_line_pull_utilisation,
       {"line_pull_utilisation", d::none, false, "line_pull / max_line_pull; 0 without a capacity"}},
      {T::body, Q::body_x, {"x", d::length, false, "origin position x (world)"}},
      {T::body, Q::body_y, {"y", d::length, false, "origin position y (world)"}},
      {T::body, Q::body_z, {"z", d::length, false, "origin position z (world)"}},
      {T::body, Q::body_roll, {"roll", d::angle, false, "roll of the body frame (z-y'-x'' Euler angles)"}},
      {T::body, Q::body_pitch, {"pitch", d::angle, false, "pitch of the body frame"}},
      {T::body, Q::body_yaw, {"yaw", d::angle, false, "yaw of the body frame"}},
      {T::body, Q::body_speed, {"speed", d::velocity, false, "speed of the body origin"}},
  };
  return table;
}

/// The intrinsic observable `name` of a target kind, or null.
inline const IntrinsicObservable* find_intrinsic(TargetKind target, const std::string& name) {
  for (const IntrinsicObservable& o : intrinsic_observables()) {
    if (o.target == target && o.spec.name == name) return &o;
  }
  return nullptr;
}

}  // namespace scn::plugin
