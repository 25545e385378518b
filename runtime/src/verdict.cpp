// The lift-plan verdict: streaming checks and built-in warnings over the accepted steps.
#include "verdict.hpp"

#include "verdict_state.hpp"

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

using verdict_detail::kG0;
using verdict_detail::kInf;
constexpr double kDeg = 180.0 / M_PI;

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

}  // namespace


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

}  // namespace scn::runtime
