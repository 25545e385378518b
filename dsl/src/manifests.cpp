// The built-in manifests: the one table of actor kinds and force modules known before any
// plug-in is loaded (paper Table 2: body, joint and wire actors; plus the collector).
#include "scn/dsl/manifests.hpp"

namespace scn::dsl {

using namespace plugin;
namespace d = plugin::dim;

bool ManifestRegistry::add_actor(ActorManifest m) {
  const std::string key = m.name;
  return actors_.emplace(key, std::move(m)).second;
}
bool ManifestRegistry::add_force(ForceModuleManifest m) {
  const std::string key = m.name;
  return forces_.emplace(key, std::move(m)).second;
}
const ActorManifest* ManifestRegistry::actor(const std::string& name) const {
  const auto it = actors_.find(name);
  return it == actors_.end() ? nullptr : &it->second;
}
const ForceModuleManifest* ManifestRegistry::force(const std::string& name) const {
  const auto it = forces_.find(name);
  return it == forces_.end() ? nullptr : &it->second;
}
std::vector<std::string> ManifestRegistry::actor_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : actors_) out.push_back(k);
  return out;
}
std::vector<std::string> ManifestRegistry::force_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : forces_) out.push_back(k);
  return out;
}
std::vector<ObservableSpec> ManifestRegistry::observables(TargetKind target) const {
  std::vector<ObservableSpec> out;
  auto add = [&](const std::vector<ObservableSpec>& list) {
    for (const auto& o : list) {
      bool seen = false;
      for (const auto& e : out) seen = seen || e.name == o.name;
      if (!seen) out.push_back(o);
    }
  };
  for (const auto& [k, m] : actors_)
    if (m.target == target) add(m.observables);
  for (const auto& [k, m] : forces_)
    if (m.target == target) add(m.observables);
  return out;
}

namespace {

SettingSpec quantity(std::string name, Dimension dim, bool per_coordinate, bool required,
                     std::optional<double> def = {}, std::string description = {}) {
  SettingSpec s;
  s.name = std::move(name);
  s.dimension = dim;
  s.per_coordinate = per_coordinate;
  s.required = required;
  s.default_value = def;
  s.description = std::move(description);
  return s;
}

SettingSpec min_zero(SettingSpec s) {
  s.min = 0.0;
  return s;
}

}  // namespace

ManifestRegistry builtin_manifests() {
  ManifestRegistry r;

  ActorManifest joint;
  joint.name = "joint";
  joint.target = TargetKind::joint;
  joint.description = "drives a joint coordinate at a rate through a PID controller";
  joint.settings = {
      quantity("rate", d::time.pow(-1), true, true, {}, "coordinate rate setpoint"),
      // The same defaults as the shipped `joint` plug-in (plugins/actors/joint.cpp).
      min_zero(quantity("kp", d::none, false, false, 1.0, "proportional gain, times M·ω²")),
      min_zero(quantity("ki", d::none, false, false, 0.5, "integral gain, times M·ω³")),
      min_zero(quantity("kd", d::none, false, false, 2.0, "derivative gain, times M·ω")),
  };
  joint.observables = {
      {"angle", d::angle, false, "revolute joint angle"},
      {"position", d::none, true, "joint coordinate"},
      {"rate", d::time.pow(-1), true, "joint coordinate rate"},
      {"torque", d::none, false, "actuator effort"},
  };
  joint.driven_observable = "position";
  joint.rate_setting = "rate";
  r.add_actor(joint);

  ActorManifest wire;
  wire.name = "wire";
  wire.target = TargetKind::wire;
  wire.description = "pays a wire in (negative rate) or out (positive) towards a length";
  SettingSpec type;
  type.name = "type";
  type.kind = ValueKind::symbol;
  type.choices = {"wire", "spring"};
  type.description = "a wire goes slack in compression, a spring does not";
  wire.settings = {quantity("rate", d::velocity, false, true, {}, "pay-out rate"), type};
  wire.observables = {
      {"length", d::length, false, "unstretched length"},
      {"tension", d::force, false, "axial force"},
      {"rate", d::velocity, false, "pay-out rate"},
  };
  wire.driven_observable = "length";
  wire.rate_setting = "rate";
  r.add_actor(wire);

  ActorManifest body;
  body.name = "body";
  body.target = TargetKind::body;
  body.description = "applies a force and torque to a body, or releases it";
  SettingSpec force;
  force.name = "force";
  force.kind = ValueKind::vector3;
  force.dimension = d::force;
  SettingSpec torque = force;
  torque.name = "torque";
  torque.dimension = d::torque;
  SettingSpec module;
  module.name = "module";
  module.kind = ValueKind::reference;
  module.description = "a force module to switch on while the action runs";
  body.settings = {force, torque, module};
  body.observables = {
      {"x", d::length, false, "COM position x"},
      {"y", d::length, false, "COM position y"},
      {"z", d::length, false, "COM position z"},
      {"speed", d::velocity, false, "COM speed"},
      {"roll", d::angle, false, ""},
      {"pitch", d::angle, false, ""},
      {"yaw", d::angle, false, ""},
  };
  r.add_actor(body);

  ActorManifest normal;
  normal.name = "normal";
  normal.target = TargetKind::none;
  normal.description = "does nothing; waits or collects triggers";
  r.add_actor(normal);

  ForceModuleManifest gravity;
  gravity.name = "gravity";
  gravity.target = TargetKind::none;
  SettingSpec g;
  g.name = "g";
  g.kind = ValueKind::vector3;
  g.dimension = d::acceleration;
  gravity.settings = {g};
  r.add_force(gravity);

  ForceModuleManifest damper;
  damper.name = "damper";
  damper.target = TargetKind::body;
  damper.settings = {min_zero(quantity("linear", d::damping, false, true)),
                     min_zero(quantity("angular", d::torque * d::time / d::angle, false, false, 0.0))};
  r.add_force(damper);

  ForceModuleManifest contact;
  contact.name = "contact";
  contact.target = TargetKind::body;
  SettingSpec with;
  with.name = "with";
  with.kind = ValueKind::reference;
  with.required = true;
  contact.settings = {with, min_zero(quantity("stiffness", d::stiffness, false, true)),
                      min_zero(quantity("damping", d::damping, false, false, 0.0)),
                      min_zero(quantity("friction", d::none, false, false, 0.3))};
  contact.observables = {{"contact_force", d::force, false, "normal contact force"}};
  r.add_force(contact);

  ForceModuleManifest spring_damper;
  spring_damper.name = "spring_damper";
  spring_damper.target = TargetKind::none;
  SettingSpec from;
  from.name = "from";
  from.kind = ValueKind::reference;
  from.required = true;
  SettingSpec to = from;
  to.name = "to";
  spring_damper.settings = {from, to, min_zero(quantity("stiffness", d::stiffness, false, true)),
                            min_zero(quantity("damping", d::damping, false, false, 0.0)),
                            min_zero(quantity("length", d::length, false, false, 0.0))};
  r.add_force(spring_damper);
  return r;
}

}  // namespace scn::dsl
