#include "scn/plugins/shipped_manifests.hpp"

#include "scn/plugin/spec.hpp"

namespace scn::plugins {

using namespace plugin;
namespace d = plugin::dim;

ActorManifest joint_actor_manifest() {
  ActorManifest m;
  m.name = "joint";
  m.target = TargetKind::joint;
  m.description = "drives a joint coordinate at a rate, or to a target position: prescribed motion (default) or a PID servo";
  m.settings = {
      quantity("rate", d::time.pow(-1)).per_coordinate().required().describe("coordinate rate setpoint"),
      symbol("mode", {"motion", "servo"}).describe("motion (default): the joint moves exactly at the rate and the effort is computed; servo: a PID controller follows the reference"),
      quantity("accel", d::time.pow(-2)).per_coordinate().min(0.0)
          .describe("motion mode: ramp the rate up at start and down at stop at this acceleration (default: at once)"),
      quantity("target", d::none).per_coordinate().describe("position to drive to at |rate| and hold; ends the action"),
      quantity("tolerance", d::none).per_coordinate().default_value(1e-3).min(0.0)
          .describe("|position − target| that ends the action"),
      quantity("kp", d::none).default_value(1.0).min(0.0).describe("servo: proportional gain, times M·ω²"),
      quantity("ki", d::none).default_value(0.5).min(0.0).describe("servo: integral gain, times M·ω³"),
      quantity("kd", d::none).default_value(2.0).min(0.0).describe("servo: derivative gain, times M·ω"),
      quantity("bandwidth", d::time.pow(-1)).default_value(10.0).min(0.0).describe("servo: controller frequency ω"),
      symbol("at_end", {"hold", "release"}).describe("hold the final position (default) or release the joint"),
  };
  m.nonzero_when = {{"rate", "target", "never reaches the target: give the rate to move at, or drop the target to hold the joint"}};
  m.driven_observable = "position";
  m.rate_setting = "rate";
  m.rate_capacity = "max_rate";
  return m;
}

ActorManifest wire_actor_manifest() {
  ActorManifest m;
  m.name = "wire";
  m.target = TargetKind::wire;
  m.description = "pays a wire in (negative rate) or out (positive) towards a length";
  m.settings = {
      quantity("rate", d::velocity).describe("hook speed: the rate of the unstretched length (give rate or line_speed)"),
      quantity("line_speed", d::velocity).describe("drum line speed, n parts × the hook speed (give rate or line_speed)"),
      quantity("accel", d::velocity / d::time).min(0.0)
          .describe("ramp the hook speed up at start and down at stop at this rate (default: at once)"),
      symbol("type", {"wire", "spring"}).describe("a wire goes slack in compression, a spring does not"),
      quantity("length", d::length).min(0.0).describe("target unstretched length; the winch stops there and the action ends"),
  };
  m.driven_observable = "length";
  m.one_of = {{"rate", "line_speed"}};
  m.rate_setting = "rate";
  m.line_rate_setting = "line_speed";
  m.rate_capacity = "max_rate";
  return m;
}

ActorManifest body_actor_manifest() {
  ActorManifest m;
  m.name = "body";
  m.target = TargetKind::body;
  m.description = "applies a force and torque to a body, or switches a force module on, while the action runs";
  m.settings = {
      vector3("force", d::force).describe("force at the centre of mass, world axes"),
      vector3("torque", d::torque).describe("couple, world axes"),
      reference("module").describe("a force module to switch on while the action runs"),
  };
  return m;
}

ActorManifest normal_actor_manifest() {
  ActorManifest m;
  m.name = "normal";
  m.target = TargetKind::none;
  m.description = "does nothing; waits or collects triggers";
  return m;
}

ForceModuleManifest gravity_module_manifest() {
  ForceModuleManifest m;
  m.name = "gravity";
  m.target = TargetKind::none;
  m.description = "uniform gravity on every body, F = m·g at the centre of mass";
  m.settings = {vector3("g", d::acceleration)
                    .describe("gravity vector, world axes (default [0, 0, -g], g = 9.80665 m/s^2 or the model's)")};
  return m;
}

ForceModuleManifest damper_module_manifest() {
  ForceModuleManifest m;
  m.name = "damper";
  m.target = TargetKind::body;
  m.description = "linear and quadratic damping of a body's translation and rotation";
  m.settings = {
      quantity("linear", d::damping).required().min(0.0).describe("c: F = −c·v (N·s/m)"),
      quantity("angular", d::torque * d::time / d::angle).default_value(0.0).min(0.0)
          .describe("c_r: n = −c_r·ω (N·m·s/rad)"),
      quantity("quadratic", d::mass / d::length).default_value(0.0).min(0.0)
          .describe("c₂: F = −c₂·|v|·v (N·s²/m²)"),
      quantity("angular_quadratic", d::inertia / d::angle.pow(2)).default_value(0.0).min(0.0)
          .describe("c_r2: n = −c_r2·|ω|·ω (N·m·s²/rad²)"),
  };
  return m;
}

ForceModuleManifest contact_module_manifest() {
  ForceModuleManifest m;
  m.name = "contact";
  m.target = TargetKind::body;
  m.description = "penalty contact of a body's points or box against the ground or a support body, with friction";
  m.settings = {
      reference("with").required().describe("'ground', or the support body (its box top face is the plane)"),
      quantity("stiffness", d::stiffness).required().min(0.0).describe("k per contact point (N/m)"),
      quantity("damping", d::damping).default_value(0.0).min(0.0).describe("c per contact point (N·s/m)"),
      quantity("friction", d::none).default_value(0.3).min(0.0).describe("Coulomb coefficient μ"),
      reference("contact_point").describe("one contact point Body.point (default: the corners of the body's box)"),
      quantity("height", d::length).default_value(0.0).describe("offset of the plane along its normal"),
      quantity("slip_velocity", d::velocity).default_value(0.01).min(1e-9)
          .describe("sliding speed below which friction is proportional to speed"),
  };
  m.observables = {observable("contact_force", d::force, "total normal contact force on the body")};
  return m;
}

ForceModuleManifest support_module_manifest() {
  ForceModuleManifest m;
  m.name = "support";
  m.target = TargetKind::body;
  m.description = "a body's box (or cylinder ends) resting on the ground or a body's top face: pressure and "
                  "Coulomb friction over a grid of points, optionally within a support pad";
  m.settings = {
      reference("with").required().describe("'ground' (z = 0), or the support body (the top face of its box)"),
      quantity("stiffness", d::stiffness / d::length.pow(2)).required().min(0.0)
          .describe("k'': contact pressure per depth (N/m^3)"),
      quantity("damping", d::damping / d::length.pow(2)).default_value(0.0).min(0.0)
          .describe("c'': contact pressure per depth rate (N.s/m^3)"),
      quantity("friction", d::none).default_value(0.3).min(0.0).describe("Coulomb coefficient mu"),
      quantity("slip_velocity", d::velocity).default_value(0.02).min(1e-9)
          .describe("v_s: sliding speed below which friction is proportional to speed"),
      vector3("pad_centre", d::length)
          .describe("centre of the support pad in the plane's axes (world, or the support body's); z raises the plane"),
      quantity("pad_length", d::length).min(0.0).describe("pad extent along the plane's x (with pad_width)"),
      quantity("pad_width", d::length).min(0.0).describe("pad extent along the plane's y (with pad_length)"),
      quantity("height", d::length).default_value(0.0).describe("offset of the plane along its normal"),
      quantity("points_x", d::none).min(1.0).max(100.0)
          .describe("grid points along the pad's (or face's) first axis; default ceil(size / 1 m) within 3..20"),
      quantity("points_y", d::none).min(1.0).max(100.0).describe("grid points along the second axis"),
  };
  ObservableSpec in_contact = observable("in_contact", d::none, "1 while the support carries load, else 0");
  in_contact.any = true;
  ObservableSpec on_support = observable("on_support", d::none, "1 while any support carries the body, else 0");
  on_support.any = true;
  m.observables = {observable("load", d::force, "normal force the support carries (on a body: over its supports)"),
                   in_contact, on_support};
  return m;
}

ForceModuleManifest spring_damper_module_manifest() {
  ForceModuleManifest m;
  m.name = "spring_damper";
  m.target = TargetKind::none;
  m.description = "linear spring and damper between two body points";
  m.settings = {
      reference("from").required().describe("point a, Body.point"),
      reference("to").required().describe("point b, Body.point"),
      quantity("stiffness", d::stiffness).required().min(0.0).describe("k (N/m)"),
      quantity("damping", d::damping).default_value(0.0).min(0.0).describe("c (N·s/m)"),
      quantity("length", d::length).default_value(0.0).min(0.0).describe("rest length L (m)"),
  };
  return m;
}

std::vector<ActorManifest> shipped_actor_manifests() {
  return {joint_actor_manifest(), wire_actor_manifest(), body_actor_manifest(), normal_actor_manifest()};
}

std::vector<ForceModuleManifest> shipped_force_manifests() {
  return {gravity_module_manifest(), damper_module_manifest(), contact_module_manifest(),
          spring_damper_module_manifest(), support_module_manifest()};
}

}  // namespace scn::plugins
