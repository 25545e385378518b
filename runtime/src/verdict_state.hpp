#pragma once
// The verdict observer's state: what each check watches and the worst values so far
// (internal to verdict.cpp).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "clearance.hpp"
#include "plant.hpp"
#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"
#include "verdict.hpp"

namespace scn::runtime {

namespace verdict_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kG0 = 9.80665;

struct Extreme {  // the worst value so far and when
  double value, time = 0;
  bool seen = false;
  void max(double v, double t) {
    if (!seen || v > value) value = v, time = t, seen = true;
  }
  void min(double v, double t) {
    if (!seen || v < value) value = v, time = t, seen = true;
  }
};

}  // namespace verdict_detail

struct VerdictObserver::State {
  using Extreme = verdict_detail::Extreme;
  static constexpr double kInf = verdict_detail::kInf;
  static constexpr double kG0 = verdict_detail::kG0;
  const RunSpec& spec;
  const Plant& plant;
  double g = kG0;

  struct Hoist {
    std::string name;
    bool body = false;
    double swl = kInf, share = kNaN(), shl = 0;
    std::vector<const mbd::Wire*> wires;  // a wire: itself; a hook: the wires ending on it
    Extreme load, daf_load, share_of;
    double now = 0;
  };
  static double kNaN() { return std::nan(""); }
  std::vector<Hoist> hoists;

  struct Sling {
    std::string name;
    const mbd::Wire* wire = nullptr;
    double mbl = kInf, safety = 1;
    Extreme load, hanging_min;
    double static_tension = -1;  // at the first instant the load hangs
    double over_mbl = -1;        // first time above the MBL
  };
  std::vector<Sling> slings;

  struct WireWatch {
    std::string name;
    const mbd::Wire* wire;
    bool slack = false;
    int episodes = 0;
    double first = -1;
  };
  std::vector<WireWatch> wires;

  struct BodyWatch {
    std::string name;
    mbd::BodyRef body;
    double mass = 0;
    mbd::Vec3 com = mbd::Vec3::Zero();
    mbd::Mat3 inertia = mbd::Mat3::Zero();  // about the centre of mass, user axes
    double speed = 0, energy = 0, kinetic = 0;  // the last committed instant; energies per kg
    double jump_time = -1, jump_dv = 0, jump_dt = 0;
    double energy_jump_time = -1, energy_jump = 0, energy_jump_dt = 0, energy_jump_bound = 0;
  };
  std::vector<BodyWatch> bodies;

  struct Gap {
    std::string a, b;
    Solid sa, sb;
    double min = 0;
    Extreme distance;
  };
  std::vector<Gap> gaps;

  struct Drive {  // a joint drive (max_torque / max_force) or a winch (max_line_pull)
    std::string name, unit;
    int mb = -1, joint = -1;
    const mbd::Wire* winch = nullptr;
    double capacity = kInf;
    Extreme effort;
  };
  std::vector<Drive> drives;

  bool has_load = false;
  std::string load_name;
  mbd::BodyRef load;
  double load_mass = 0, weight = 0, daf = 1;
  bool daf_given = false, daf_below_table = false;
  double tilt_limit = 0, slack_fraction = 0.1, share_tolerance = 0.05;
  Extreme tilt;
  // The modules that can carry the load (support, contact) and the observable that says so.
  struct Carrier {
    const mbd::ForceElement* element;
    std::string observable;  // in_contact (1 while carrying) or contact_force (> 0 while carrying)
  };
  std::vector<Carrier> contacts;

  // The lift's windows: when the checks they name are judged.
  struct Window {
    bool during = true;
    std::vector<std::size_t> actions;  // indices of RunSpec::actions
  };
  std::vector<Window> windows;
  std::vector<std::string> window_text;  // per window: "during A, B" / "except A, B"
  // The window of each check key (scn/plugin/capacities.hpp lift_check_keys()), −1: always.
  int window_of(const std::string& key) const {
    for (std::size_t i = 0; i < spec.lift.windows.size(); ++i)
      for (const auto& k : spec.lift.windows[i].checks)
        if (k == key) return static_cast<int>(i);
    return -1;
  }
  int w_hook = -1, w_daf = -1, w_share = -1, w_tilt = -1, w_sling = -1, w_slack = -1, w_gap = -1, w_effort = -1;
  const std::vector<scenario::ActorPhase>* phases = nullptr;

  std::vector<VerdictWarning> guards;
  double last_t = -1;
  bool first = true;

  // One observed instant, committed when the next one is not earlier (the plant may be
  // integrated a step beyond the run's end: such a step is dropped).
  struct Snapshot {
    double t = -1;
    bool valid = false, hanging = true;
    double tilt = 0;
    std::vector<double> hooks, slings, gaps, speeds, energies, kinetic, efforts;
    std::vector<char> slack, open;  // open: per window, whether its checks are judged now
  };
  Snapshot pending, next;
  static bool open(const Snapshot& x, int window) { return window < 0 || x.open[static_cast<std::size_t>(window)] != 0; }
  void sample(double t, Snapshot& out) const;
  void commit(const Snapshot& x);

  State(const RunSpec& s, const Plant& p) : spec(s), plant(p) {}

  const mbd::Wire* wire(const std::string& name, const Origin& origin) const {
    for (const auto& [n, w] : plant.wires)
      if (n == name) return w;
    throw CompileError(origin + "unknown wire '" + name + "'");
  }
  mbd::BodyRef body(const std::string& name, const Origin& origin) const {
    const auto it = plant.entities.find(name);
    if (it == plant.entities.end() || it->second.kind != plugin::TargetKind::body)
      throw CompileError(origin + "unknown body '" + name + "'");
    return it->second.body;
  }
  Solid solid(const std::string& name, const Origin& origin) const {
    Solid s;
    s.body = body(name, origin);
    for (const mbd::MultibodySpec& mb : spec.multibodies)
      for (const mbd::BodySpec& b : mb.bodies)
        if (b.name == name) s.shape = b.shape;
    for (const FixedBodySpec& f : spec.fixed_bodies)
      if (f.name == name) s.shape = f.shape;
    return s;
  }
  double mass(const std::string& name) const {
    for (const mbd::MultibodySpec& mb : spec.multibodies)
      for (const mbd::BodySpec& b : mb.bodies)
        if (b.name == name) return b.mass;
    return 0.0;
  }
  // The load hangs while none of the modules that can carry it does: from lift-off (or t = 0
  // for a load the statics hang) to set-down.
  bool hanging() const {
    for (const Carrier& c : contacts)
      if (const auto f = plugin::observable(*c.element, c.observable); f && *f > 0) return false;
    return true;
  }
  static double hook(const Hoist& h) {
    double sum = 0;
    for (const mbd::Wire* w : h.wires) sum += w->total_tension();
    return sum;
  }
};

}  // namespace scn::runtime
