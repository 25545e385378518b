#pragma once
// RunSpec → the plant: the World (multibodies, fixed bodies, wires, force modules from the
// plug-ins), the shared environment, the named entities the scenario refers to, and the
// initial state. Internal to the runtime.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scn/runtime/run_spec.hpp"
#include "scn/runtime/simulation.hpp"

namespace scn::runtime {

struct Plant {
  plugin::Environment environment;  // first: outlives the force elements made with it
  mbd::World world;
  std::map<std::string, plugin::Target> entities;         // bodies (fixed ones too), joints, wires
  std::vector<std::pair<std::string, mbd::Wire*>> wires;  // in declaration order
  std::map<std::string, int> modules;                     // instance name → World force index
  std::vector<std::string> fixed_bodies;
  mbd::VecX x0;                                           // initial state
  std::vector<std::pair<mbd::Wire*, double>> wire_lengths0;

  /// Builds everything; throws CompileError naming the element and its origin.
  Plant(const RunSpec& spec, const Factories& factories);
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// A point "Body.point" or a body "Body" (its origin) as the plug-ins see it.
  [[nodiscard]] plugin::PointRef point_ref(const std::string& dotted, const Origin& origin) const;
  /// `Body.point` → (body, point), the body the longest dotted prefix that names one
  /// (`FC.hull.fl_fwd_port` → `FC.hull`, `fl_fwd_port`); the point empty for a bare body.
  [[nodiscard]] std::pair<std::string, std::string> split_body_point(const std::string& dotted) const;
  /// Settings with their references resolved in the World.
  [[nodiscard]] plugin::Settings resolve(const SettingsSpec& s, const Origin& origin) const;
  [[nodiscard]] plugin::Target target(const std::string& name, plugin::TargetKind kind, const Origin& origin) const;
  /// The wires' initial unstretched lengths and rates, and the World evaluated at x0.
  void restore_initial_state();

 private:
  void build_bodies(const RunSpec& spec);
  void build_wires(const RunSpec& spec);
  void build_modules(const RunSpec& spec, const Factories& factories);
  void build_initial_state(const RunSpec& spec);
  /// The statics' starting guess for a floating body that init does not place and that hangs
  /// on a wire: under the wire's other end, the wire vertical at its unstretched length.
  void hang_unplaced_bodies(const RunSpec& spec);
  std::pair<mbd::BodyRef, mbd::Vec3> body_point(const std::string& body, const std::string& point,
                                                const Origin& origin) const;
  const RunSpec& spec_;  // outlives the plant (owned by the Simulation)
};

}  // namespace scn::runtime
