#include "observables.hpp"

#include <cmath>

#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"

namespace scn::runtime {

std::function<double()> bind_intrinsic(plugin::Quantity q, const plugin::Target& t, const mbd::World& w) {
  using Q = plugin::Quantity;
  const int mb = t.multibody, j = t.joint;
  const mbd::BodyRef b = t.body;
  const mbd::Wire* wire = t.wire;
  switch (q) {
    case Q::joint_angle:
    case Q::joint_position: return [&w, mb, j] { return w.joint_position(mb, j); };
    case Q::joint_rate: return [&w, mb, j] { return w.joint_velocity(mb, j); };
    case Q::joint_torque:
    case Q::joint_force: return [&w, mb, j] { return w.joint_effort(mb, j); };
    case Q::joint_torque_utilisation: {
      const double cap = w.model(mb).max_effort(j);
      if (!std::isfinite(cap)) return [] { return 0.0; };
      return [&w, mb, j, cap] { return std::abs(w.joint_effort(mb, j)) / cap; };
    }
    case Q::wire_length: return [&w, wire] { return wire->unstretched_length(w.time()); };
    case Q::wire_span: return [wire] { return wire->length(); };
    case Q::wire_tension: return [wire] { return wire->total_tension(); };
    case Q::wire_tension_per_part: return [wire] { return wire->tension_per_part(); };
    case Q::wire_rate: return [wire] { return wire->pay_rate(); };
    case Q::wire_elongation: return [wire] { return wire->elongation(); };
    case Q::wire_slack: return [wire] { return wire->slack() ? 1.0 : 0.0; };
    case Q::wire_line_speed: return [&w, wire] { return wire->params().parts * wire->pay_rate(w.time()); };
    case Q::wire_line_pull: return [wire] { return wire->line_pull(); };
    case Q::wire_line_pull_utilisation: {
      const double cap = wire->params().max_line_pull;
      if (!std::isfinite(cap)) return [] { return 0.0; };
      return [wire, cap] { return wire->line_pull() / cap; };
    }
    case Q::body_x: return [&w, b] { return w.body_position(b).x(); };
    case Q::body_y: return [&w, b] { return w.body_position(b).y(); };
    case Q::body_z: return [&w, b] { return w.body_position(b).z(); };
    case Q::body_roll: return [&w, b] { return w.body_euler_angles(b).x(); };
    case Q::body_pitch: return [&w, b] { return w.body_euler_angles(b).y(); };
    case Q::body_yaw: return [&w, b] { return w.body_euler_angles(b).z(); };
    case Q::body_speed: return [&w, b] { return w.point_velocity(b, mbd::Vec3::Zero()).norm(); };
  }
  throw CompileError("'" + t.name + "': an observable that cannot be read");
}

std::function<double()> bind_observable(const ObservableSpec& o, const Plant& plant, const ActorSource& actors) {
  if (o.provider == ObservableSpec::Provider::probe) {  // η(x, y, t) of the incident waves
    const plugin::Sea& sea = plant.environment.sea;
    const mbd::World& w = plant.world;
    const double x = o.probe_x, y = o.probe_y;
    return [&sea, &w, x, y] { return sea.waves ? sea.waves->elevation(x, y, w.time()) : 0.0; };
  }
  const plugin::Target t = plant.target(o.target, o.target_kind, o.origin);
  switch (o.provider) {
    case ObservableSpec::Provider::intrinsic: return bind_intrinsic(o.quantity, t, plant.world);
    case ObservableSpec::Provider::module: {
      // The sum over the module instances on the target that declare it (two contact modules
      // on one block carry its weight together).
      std::vector<const mbd::ForceElement*> elements;
      for (const std::string& m : o.modules) {
        const auto it = plant.modules.find(m);
        if (it == plant.modules.end()) throw CompileError(o.origin + "force module '" + m + "' is not in the model");
        elements.push_back(&plant.world.force(it->second));
      }
      const std::string name = o.name, where = o.origin + "'" + o.target + "." + o.name + "'";
      return [elements, name, where] {
        double sum = 0.0;
        for (const mbd::ForceElement* e : elements) {
          const std::optional<double> v = plugin::observable(*e, name);
          if (!v) throw RunError(where + ": force module '" + e->name() + "' declares '" + name +
                                 "' in its manifest but does not report it (a fault of the plug-in)");
          sum += *v;
        }
        return sum;
      };
    }
    case ObservableSpec::Provider::probe: break;  // above
    case ObservableSpec::Provider::actor: {
      const std::string target = o.target, kind = o.actor_kind, name = o.name;
      const std::string where = o.origin + "'" + o.target + "." + o.name + "'";
      return [actors, target, kind, name, where] {
        const plugin::ActorBehaviour* b = actors(target, kind);
        if (b == nullptr) return 0.0;  // no action of that kind has run on the target yet
        const std::optional<double> v = plugin::observable(*b, name);
        if (!v) throw RunError(where + ": actor kind '" + kind + "' declares '" + name +
                               "' in its manifest but does not report it (a fault of the plug-in)");
        return *v;
      };
    }
  }
  throw CompileError(o.origin + "'" + o.target + "." + o.name + "' has no provider");
}

}  // namespace scn::runtime
