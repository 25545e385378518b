#pragma once
// The run spec: everything a run needs, as plain data in SI, with no type of the language.
// `compile()` (compile.hpp) makes it from a checked .scn document; a scenario built in C++
// fills it directly and runs the same way (Simulation, simulation.hpp).
//
//   multibodies   trees of bodies (mass, inertia, shape with its size) and joints
//   fixed bodies  welded to the ground at a placement; their points are ground points
//   wires         end points and parameters (EA, damping time, parts, L0, type)
//   modules       force-module requests: kind, target, settings (references by name)
//   observables   every observable a condition names, with who provides it
//   actions       actor-kind requests with triggers, intervals, poll step and `until`
//   guards, stop  conditions over observable ids (scenario/condition.hpp)
#include <map>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "scn/env/spec.hpp"
#include "scn/mbd/forces.hpp"
#include "scn/mbd/model.hpp"
#include "scn/plugin/api.hpp"
#include "scn/plugin/observables.hpp"
#include "scn/scenario/condition.hpp"
#include "scn/solve/integrator.hpp"

namespace scn::runtime {

/// A spec that cannot be turned into a runnable model; the message names the element and
/// its source position.
class CompileError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line:col: " of the element's source, prefixed to messages ("" for C++-built specs).
using Origin = std::string;

struct FixedBodySpec {
  std::string name;
  mbd::Placement placement;  ///< in the world
  mbd::Shape shape;
  Origin origin;
};

/// A point on a body (movable or fixed), in the body's frame.
struct PointSpec {
  std::string body;
  mbd::Vec3 position = mbd::Vec3::Zero();
};

struct WireSpec {
  std::string name;
  PointSpec a, b;
  mbd::Wire::Params params;
  Origin origin;
};

/// Settings as the manifest checked them; references are names ("Body.point", "Body",
/// "ground", a module instance) resolved when the World is built.
struct SettingsSpec {
  plugin::Settings values;
  std::vector<std::string> references;  ///< names of the settings that are references
};

struct ModuleSpec {
  std::string name, kind;
  std::string target;  ///< entity name, empty for global modules
  plugin::TargetKind target_kind = plugin::TargetKind::none;
  SettingsSpec settings;
  Origin origin;
  std::vector<plugin::ObservableSpec> observables;  ///< the kind's, from its manifest: recorded as columns
};

/// An observable a condition names, and who provides it.
struct ObservableSpec {
  enum class Provider { intrinsic, module, actor, probe };
  std::string target, name;            ///< `target.name` as written
  plugin::TargetKind target_kind = plugin::TargetKind::none;
  Provider provider = Provider::intrinsic;
  plugin::Quantity quantity{};         ///< intrinsic
  std::vector<std::string> modules;    ///< module instances on the target that report it (summed)
  bool any = false;                    ///< module: 1 when any of them reports non-zero, else 0
  std::string actor_kind;              ///< actor: the kind whose running behaviour reports it
  double probe_x = 0, probe_y = 0;     ///< probe: the wave probe's point (world, m)
  std::string unit;                    ///< SI unit text for results ("N", "rad", …)
  Origin origin;
};

struct ActionSpec {
  std::string id, title, kind;
  std::string target;
  plugin::TargetKind target_kind = plugin::TargetKind::none;
  SettingsSpec settings;
  scenario::TriggerExpr trigger;
  double interval = 0.0;  ///< s
  double poll = 0.1;      ///< the actor's unit time step Δt (s)
  std::optional<scenario::Condition> until;
  Origin origin;
};

struct GuardSpec {
  std::string id;
  scenario::Condition condition;
  double hold = 0.0;
  std::vector<std::int32_t> interrupts;
  Origin origin;
};

struct IntegratorSpec {
  std::string method = "rk4";               ///< a name make_integrator accepts
  solve::IntegratorOptions options;
  Origin origin;
};

struct JointInit {
  std::string joint;
  std::optional<double> position, velocity;
  Origin origin;
};
struct BodyInit {
  std::string body;
  mbd::Vec3 position = mbd::Vec3::Zero(), rpy = mbd::Vec3::Zero(), velocity = mbd::Vec3::Zero();
  Origin origin;
};
struct WireInit {
  std::string wire;
  double length = 0.0;
  Origin origin;
};

/// Capacities on a wire or a body (SWL, MBL, safety_factor, share; scn/plugin/capacities.hpp).
struct CapacitySpec {
  std::string entity;
  plugin::TargetKind kind = plugin::TargetKind::wire;
  SettingsSpec settings;
  Origin origin;
};

/// A clearance between two bodies' shapes.
struct ClearanceSpec {
  std::string a, b;
  SettingsSpec settings;  ///< `min`
  Origin origin;
};

/// When checks are judged (scn/plugin/capacities.hpp window_settings()): the check keys
/// (lift_check_keys()), judged while (`during`) or except while one of the actions (ids of
/// RunSpec::actions) is under way, from its trigger to its end.
struct CheckWindowSpec {
  std::vector<std::string> checks;
  bool during = true;
  std::vector<std::string> actions;
  Origin origin;
};

/// The lift plan: class, design DAF, load, limits (scn/plugin/capacities.hpp lift_settings()).
struct LiftSpec {
  bool present = false;
  SettingsSpec settings;
  std::vector<ClearanceSpec> clearances;
  std::vector<CheckWindowSpec> windows;
  Origin origin;
};

struct RunSpec {
  std::vector<mbd::MultibodySpec> multibodies;
  std::vector<Origin> multibody_origins;
  std::vector<FixedBodySpec> fixed_bodies;
  /// Named points of every body (movable or fixed), in the body's frame.
  std::map<std::string, std::vector<std::pair<std::string, mbd::Vec3>>> points;
  std::vector<WireSpec> wires;
  std::vector<ModuleSpec> modules;
  mbd::Vec3 gravity{0.0, 0.0, -9.80665};
  env::SeaSpec sea;
  env::AirSpec air;
  Origin environment_origin;  ///< of the `sea`/`air` blocks
  IntegratorSpec integrator;
  std::vector<JointInit> joint_init;
  std::vector<BodyInit> body_init;
  std::vector<WireInit> wire_init;
  bool statics = true;  ///< solve the static equilibrium before the dynamics (`init { statics }`)
  std::vector<ObservableSpec> observables;
  std::vector<ActionSpec> actions;
  std::vector<GuardSpec> guards;
  std::optional<scenario::Condition> stop;
  std::vector<CapacitySpec> capacities;  ///< for the verdict only: they never change the run
  LiftSpec lift;
};

}  // namespace scn::runtime
