// The lift-plan verdict: streaming checks and built-in warnings over the accepted steps.
#include "verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scn/plugin/capacities.hpp"
#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"

namespace scn::runtime {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = 180.0 / M_PI;
constexpr double kG0 = 9.80665;

/// A setting's number, else its declared default, else `fallback`.
double number(const SettingsSpec& s, const std::vector<plugin::SettingSpec>& table, const std::string& name,
              double fallback = std::nan("")) {
  if (s.values.has(name)) return s.values.number(name);
  for (const auto& d : table)
    if (d.name == name && d.default_value) return *d.default_value;
  return fallback;
}

std::string text(double x, int precision = 4) {
  std::ostringstream os;
  os.precision(precision);
  os << x;
  return os.str();
}

/// A body's shape in the world at the current state.
struct Solid {
  mbd::BodyRef body;
  mbd::Vec3 centre_in_body = mbd::Vec3::Zero();  ///< the shape's centre (the COM) in the body's frame
  mbd::Shape shape;
};

/// Half the extent of the shape's projection on the unit axis n (support function).
double half_extent(const mbd::Shape& s, const mbd::Mat3& R, const mbd::Vec3& n) {
  switch (s.kind) {
    case mbd::Shape::Kind::box:
      return 0.5 * (s.size.x() * std::abs(R.col(0).dot(n)) + s.size.y() * std::abs(R.col(1).dot(n)) +
                    s.size.z() * std::abs(R.col(2).dot(n)));
    case mbd::Shape::Kind::cylinder: {  // radius size.x, length size.y along the body's z
      const double c = std::abs(R.col(2).dot(n));
      return 0.5 * s.size.y() * c + s.size.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    case mbd::Shape::Kind::sphere: return s.size.x();
    case mbd::Shape::Kind::none: break;
  }
  return 0.0;
}

/// A lower bound of the distance between two shapes (negative: they overlap): the largest gap
/// between their projections on the candidate separating axes — both shapes' axes, their
/// nine cross products and the centre line. Exact for face-to-face and edge-to-edge
/// approaches of boxes; never larger than the true distance (a projection does not lengthen).
double distance_lower_bound(const mbd::World& w, const Solid& a, const Solid& b) {
  const mbd::Mat3 Ra = w.body_rotation(a.body), Rb = w.body_rotation(b.body);
  const mbd::Vec3 ca = w.point_position(a.body, a.centre_in_body), cb = w.point_position(b.body, b.centre_in_body);
  const mbd::Vec3 d = cb - ca;
  double best = -kInf;
  auto axis = [&](mbd::Vec3 n) {
    const double len = n.norm();
    if (len < 1e-9) return;
    n /= len;
    best = std::max(best, std::abs(d.dot(n)) - half_extent(a.shape, Ra, n) - half_extent(b.shape, Rb, n));
  };
  for (int i = 0; i < 3; ++i) {
    axis(Ra.col(i));
    axis(Rb.col(i));
    for (int j = 0; j < 3; ++j) axis(Ra.col(i).cross(Rb.col(j)));
  }
  axis(d);
  if (best == -kInf) best = -(half_extent(a.shape, Ra, mbd::Vec3::UnitZ()) + half_extent(b.shape, Rb, mbd::Vec3::UnitZ()));
  return best;
}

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

}  // namespace

struct VerdictObserver::State {
  const RunSpec& spec;
  const Plant& plant;
  double g = kG0;

  struct Hoist {
    std::string name;
    bool body = false;
    double swl = kInf, share = kNaN(), shl = 0;
    std::vector<const mbd::Wire*> wires;  // a wire: itself; a hook: the wires ending on it
    Extreme load, share_of;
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
    double speed = 0;
    double jump_time = -1, jump_dv = 0, jump_dt = 0;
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
  std::vector<const mbd::ForceElement*> contacts;  // contact modules on the load

  std::vector<VerdictWarning> guards;
  double last_t = -1;
  bool first = true;

  // One observed instant, committed when the next one is not earlier (the plant may be
  // integrated a step beyond the run's end: such a step is dropped).
  struct Snapshot {
    double t = -1;
    bool valid = false, hanging = true;
    double tilt = 0;
    std::vector<double> hooks, slings, gaps, speeds, efforts;
    std::vector<char> slack;
  };
  Snapshot pending, next;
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
        if (b.name == name) s.centre_in_body = b.com, s.shape = b.shape;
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
  bool hanging() const {
    for (const mbd::ForceElement* e : contacts)
      if (const auto f = plugin::observable(*e, "contact_force"); f && *f > 0) return false;
    return true;
  }
  static double hook(const Hoist& h) {
    double sum = 0;
    for (const mbd::Wire* w : h.wires) sum += w->total_tension();
    return sum;
  }
};

VerdictObserver::VerdictObserver(const RunSpec& spec, const Plant& plant) : s_(std::make_unique<State>(spec, plant)) {
  State& s = *s_;
  s.g = spec.gravity.norm() > 0 ? spec.gravity.norm() : kG0;
  for (const CapacitySpec& c : spec.capacities) {
    const auto& table = c.kind == plugin::TargetKind::wire ? plugin::wire_capacities() : plugin::body_capacities();
    if (c.settings.values.has("SWL")) {
      State::Hoist h;
      h.name = c.entity;
      h.body = c.kind == plugin::TargetKind::body;
      h.swl = c.settings.values.number("SWL");
      h.share = number(c.settings, table, "share");
      if (h.body) {
        s.body(c.entity, c.origin);
        for (const WireSpec& w : spec.wires)
          if (w.b.body == c.entity) h.wires.push_back(s.wire(w.name, c.origin));
      } else {
        h.wires.push_back(s.wire(c.entity, c.origin));
      }
      s.hoists.push_back(std::move(h));
    }
    if (c.kind == plugin::TargetKind::wire && c.settings.values.has("MBL")) {
      State::Sling sl;
      sl.name = c.entity;
      sl.wire = s.wire(c.entity, c.origin);
      sl.mbl = c.settings.values.number("MBL");
      sl.safety = number(c.settings, table, "safety_factor", 1.0);
      s.slings.push_back(std::move(sl));
    }
  }
  for (const auto& [name, w] : plant.wires) s.wires.push_back({name, w});
  for (const mbd::MultibodySpec& mb : spec.multibodies)
    for (const mbd::BodySpec& b : mb.bodies) s.bodies.push_back({b.name, s.body(b.name, "")});

  const SettingsSpec& ls = spec.lift.settings;
  const auto& lt = plugin::lift_settings();
  if (ls.values.has("load")) {
    s.has_load = true;
    s.load_name = ls.values.get("load").text;
    s.load = s.body(s.load_name, spec.lift.origin);
    s.load_mass = s.mass(s.load_name);
    s.weight = s.g * (s.load_mass + number(ls, lt, "rigging", 0.0));
    for (const ModuleSpec& m : spec.modules)
      if (m.target == s.load_name)
        if (const auto it = plant.modules.find(m.name); it != plant.modules.end())
          s.contacts.push_back(&plant.world.force(it->second));
  }
  s.daf_given = ls.values.has("DAF");
  s.tilt_limit = number(ls, lt, "tilt_limit", (s.hoists.size() >= 2 ? 3.0 : 2.0) / kDeg);
  s.slack_fraction = number(ls, lt, "slack_fraction", 0.1);
  s.share_tolerance = number(ls, lt, "share_tolerance", 0.05);
  for (const ClearanceSpec& c : spec.lift.clearances) {
    State::Gap gap;
    gap.a = c.a;
    gap.b = c.b;
    gap.sa = s.solid(c.a, c.origin);
    gap.sb = s.solid(c.b, c.origin);
    gap.min = number(c.settings, plugin::clearance_settings(), "min", 0.0);
    s.gaps.push_back(std::move(gap));
  }
  // Drive capacities (the joints' max_torque / max_force, the winches' max_line_pull).
  const mbd::World& world = plant.world;
  for (int mb = 0; mb < world.num_multibodies(); ++mb) {
    const mbd::Model& m = world.model(mb);
    for (int j = 0; j < m.num_bodies(); ++j)
      if (m.joint_nq(j) == 1 && std::isfinite(m.max_effort(j)))
        s.drives.push_back({m.joint_name(j), m.joint_type(j) == mbd::JointType::prismatic ? "N" : "N.m", mb, j, nullptr,
                            m.max_effort(j), {}});
  }
  for (const auto& [name, w] : plant.wires)
    if (std::isfinite(w->params().max_line_pull)) s.drives.push_back({name, "N", -1, -1, w, w->params().max_line_pull, {}});
  for (State::Snapshot* x : {&s.pending, &s.next}) {
    x->efforts.resize(s.drives.size());
    x->hooks.resize(s.hoists.size());
    x->slings.resize(s.slings.size());
    x->gaps.resize(s.gaps.size());
    x->speeds.resize(s.bodies.size());
    x->slack.resize(s.wires.size());
  }
}

VerdictObserver::~VerdictObserver() = default;

void VerdictObserver::State::sample(double t, Snapshot& out) const {
  const mbd::World& w = plant.world;
  out.t = t;
  out.valid = true;
  for (std::size_t i = 0; i < hoists.size(); ++i) out.hooks[i] = hook(hoists[i]);
  for (std::size_t i = 0; i < slings.size(); ++i) out.slings[i] = slings[i].wire->total_tension();
  out.hanging = hanging();
  out.tilt = has_load ? std::acos(std::clamp(w.body_rotation(load)(2, 2), -1.0, 1.0)) : 0.0;
  for (std::size_t i = 0; i < gaps.size(); ++i) out.gaps[i] = distance_lower_bound(w, gaps[i].sa, gaps[i].sb);
  for (std::size_t i = 0; i < bodies.size(); ++i) out.speeds[i] = w.point_velocity(bodies[i].body, mbd::Vec3::Zero()).norm();
  for (std::size_t i = 0; i < wires.size(); ++i) out.slack[i] = wires[i].wire->slack() ? 1 : 0;
  for (std::size_t i = 0; i < drives.size(); ++i)
    out.efforts[i] = std::abs(drives[i].winch != nullptr ? drives[i].winch->line_pull() : w.joint_effort(drives[i].mb, drives[i].joint));
}

void VerdictObserver::State::commit(const Snapshot& x) {
  const double t = x.t;
  if (first) {  // the planned loads, from the weight (or the hook loads at t = 0 without a load)
    first = false;
    if (!has_load) {
      weight = 0;
      for (double h : x.hooks) weight += h;
    }
    double given = 0;  // hoists without a planned share split what the others leave equally
    int open = 0;
    for (const auto& h : hoists) {
      if (std::isnan(h.share)) ++open;
      else given += h.share;
    }
    const double planned_left = open > 0 ? std::max(0.0, 1.0 - given) / open : 0.0;
    for (std::size_t i = 0; i < hoists.size(); ++i) {
      Hoist& h = hoists[i];
      if (std::isnan(h.share)) h.share = planned_left;
      h.shl = has_load ? weight * h.share : x.hooks[i];
    }
    const SettingsSpec& ls = spec.lift.settings;
    const std::string cls = ls.values.has("class") ? ls.values.get("class").text : "onshore";
    const plugin::LiftClass c = cls == "offshore" ? plugin::LiftClass::offshore
                                : cls == "inshore" ? plugin::LiftClass::inshore
                                                   : plugin::LiftClass::onshore;
    daf = daf_given ? ls.values.number("DAF") : plugin::design_daf(c, weight / g / 1000.0, &daf_below_table);
  }
  // Hoists and hooks: loads and shares.
  double sum = 0;
  for (std::size_t i = 0; i < hoists.size(); ++i) {
    hoists[i].load.max(x.hooks[i], t);
    sum += x.hooks[i];
  }
  if (hoists.size() >= 2 && weight > 0 && sum >= 0.5 * weight)
    for (std::size_t i = 0; i < hoists.size(); ++i) hoists[i].share_of.max(x.hooks[i] / sum, t);
  // Slings.
  for (std::size_t i = 0; i < slings.size(); ++i) {
    Sling& sl = slings[i];
    const double T = x.slings[i];
    sl.load.max(T, t);
    if (T > sl.mbl && sl.over_mbl < 0) sl.over_mbl = t;
    if (x.hanging) {
      if (sl.static_tension < 0) sl.static_tension = T;
      sl.hanging_min.min(T, t);
    }
  }
  if (has_load) tilt.max(x.tilt, t);
  for (std::size_t i = 0; i < drives.size(); ++i) drives[i].effort.max(x.efforts[i], t);
  for (std::size_t i = 0; i < gaps.size(); ++i) gaps[i].distance.min(x.gaps[i], t);
  // Built-in watches: slack onsets, speed jumps.
  for (std::size_t i = 0; i < wires.size(); ++i) {
    WireWatch& ww = wires[i];
    const bool slack = x.slack[i] != 0;
    if (slack && !ww.slack && last_t >= 0) {
      ++ww.episodes;
      if (ww.first < 0) ww.first = t;
    }
    ww.slack = slack;
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyWatch& b = bodies[i];
    const double v = x.speeds[i];
    if (last_t >= 0 && b.jump_time < 0) {
      const double dt = t - last_t, dv = std::abs(v - b.speed);
      if (dt > 0 && dv > 1.0 && dv / dt > 10 * kG0) b.jump_time = t, b.jump_dv = dv, b.jump_dt = dt;
    }
    b.speed = v;
  }
  last_t = t;
}

void VerdictObserver::observe(double t) {
  State& s = *s_;
  s.sample(t, s.next);
  if (s.pending.valid && s.pending.t <= t) s.commit(s.pending);
  std::swap(s.pending, s.next);
}

void VerdictObserver::guard_fired(const std::string& guard, double t) {
  if (s_->guards.size() < 100) s_->guards.push_back({"guard", guard, t, "guard " + guard + " fired"});
}

Verdict VerdictObserver::finish(double end_time) {
  if (s_->pending.valid && s_->pending.t <= end_time * (1 + 1e-12) + 1e-12) s_->commit(s_->pending);
  s_->pending.valid = false;
  const State& s = *s_;
  Verdict v;
  auto check = [&](std::string name, std::string subject, double value, double limit, std::string unit, double time,
                   bool upper) {
    VerdictCheck c{std::move(name), std::move(subject), value, limit, std::move(unit), 0, time, ""};
    const double scale = std::abs(limit) > 0 ? std::abs(limit) : 1.0;
    c.margin = (upper ? limit - value : value - limit) / scale;
    c.status = c.margin >= -1e-12 ? "PASS" : "FAIL";
    v.checks.push_back(std::move(c));
  };
  for (const auto& h : s.hoists) {
    check("static hook load x DAF", h.name, h.shl * s.daf, h.swl, "N", 0.0, true);
    if (h.load.seen) check("dynamic hook load", h.name, h.load.value, h.swl, "N", h.load.time, true);
    if (h.load.seen && h.shl > 0) check("DAF", h.name, h.load.value / h.shl, s.daf, "1", h.load.time, true);
    if (h.share_of.seen) check("load share", h.name, h.share_of.value, h.share + s.share_tolerance, "1", h.share_of.time, true);
  }
  if (s.has_load && s.tilt.seen) check("block tilt", s.load_name, s.tilt.value * kDeg, s.tilt_limit * kDeg, "deg", s.tilt.time, true);
  for (const auto& sl : s.slings) {
    if (sl.load.seen) check("sling load", sl.name, sl.load.value, sl.mbl / sl.safety, "N", sl.load.time, true);
    if (sl.hanging_min.seen && sl.static_tension > 0)
      check("slack sling", sl.name, sl.hanging_min.value, s.slack_fraction * sl.static_tension, "N", sl.hanging_min.time, false);
    else
      v.warnings.push_back({"slack_sling", sl.name, 0.0,
                            "slack sling not checked: the sling never carried a static tension while the load hung"});
    if (sl.over_mbl >= 0)
      v.warnings.push_back({"over_mbl", sl.name, sl.over_mbl, "tension above the MBL (" + text(sl.mbl) + " N)"});
  }
  for (const auto& d : s.drives)
    if (d.effort.seen)
      check(d.winch != nullptr ? "winch line pull" : "joint effort", d.name, d.effort.value, d.capacity, d.unit, d.effort.time, true);
  for (const auto& gap : s.gaps)
    if (gap.distance.seen) check("clearance", gap.a + " - " + gap.b, gap.distance.value, gap.min, "m", gap.distance.time, false);
  if (!s.hoists.empty() && !s.daf_given && s.daf_below_table)
    v.warnings.push_back({"daf_table", s.has_load ? s.load_name : s.hoists.front().name, 0.0,
                          "the weight " + text(s.weight / s.g / 1000.0) +
                              " t is below the DAF table (100 t): its 100-300 t row is used; give DAF in the lift"});
  for (const auto& ww : s.wires)
    if (ww.episodes > 0)
      v.warnings.push_back({"slack", ww.name, ww.first,
                            "wire went slack" + (ww.episodes > 1 ? " (" + std::to_string(ww.episodes) + " times)" : std::string())});
  for (const auto& b : s.bodies)
    if (b.jump_time >= 0)
      v.warnings.push_back({"jump", b.name, b.jump_time,
                            "speed changed by " + text(b.jump_dv) + " m/s in one step of " + text(b.jump_dt) + " s (" +
                                text(b.jump_dv / b.jump_dt / kG0, 3) + " g): the step may be too large for a stiff contact"});
  v.warnings.insert(v.warnings.end(), s.guards.begin(), s.guards.end());
  const bool fail = std::any_of(v.checks.begin(), v.checks.end(), [](const VerdictCheck& c) { return c.status == "FAIL"; });
  const bool warn = std::any_of(v.checks.begin(), v.checks.end(), [](const VerdictCheck& c) { return c.status == "WARN"; });
  v.status = fail ? "FAIL" : warn ? "WARN" : "PASS";
  return v;
}

std::string verdict_json(const Verdict& v) {
  using J = nlohmann::ordered_json;
  J j;
  j["status"] = v.status;
  j["checks"] = J::array();
  auto num = [](double x) { return std::isfinite(x) ? J(x) : J(nullptr); };
  for (const VerdictCheck& c : v.checks)
    j["checks"].push_back({{"name", c.name},
                           {"subject", c.subject},
                           {"value", num(c.value)},
                           {"limit", num(c.limit)},
                           {"unit", c.unit},
                           {"margin", num(c.margin)},
                           {"time_of_worst", c.time_of_worst},
                           {"status", c.status}});
  j["warnings"] = J::array();
  for (const VerdictWarning& w : v.warnings)
    j["warnings"].push_back({{"kind", w.kind}, {"subject", w.subject}, {"time", w.time}, {"message", w.message}});
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace scn::runtime
