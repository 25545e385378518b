// The lift-plan verdict: streaming checks and built-in warnings over the accepted steps.
#include "verdict.hpp"

#include "verdict_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scn/plugin/capacities.hpp"
#include "scn/mbd/algorithms.hpp"
#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/scenario/models.hpp"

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
    for (const mbd::BodySpec& b : mb.bodies) {
      State::BodyWatch w;
      w.name = b.name;
      w.body = s.body(b.name, "");
      w.mass = b.mass;
      w.com = b.com;
      w.inertia = b.inertia;
      s.bodies.push_back(std::move(w));
    }

  const SettingsSpec& ls = spec.lift.settings;
  const auto& lt = plugin::lift_settings();
  if (ls.values.has("load")) {
    s.has_load = true;
    s.load_name = ls.values.get("load").text;
    s.load = s.body(s.load_name, spec.lift.origin);
    s.load_mass = s.mass(s.load_name);
    s.weight = s.g * (s.load_mass + number(ls, lt, "rigging", 0.0));
    // The modules that can carry the load, by the observable their manifest declares.
    for (const ModuleSpec& m : spec.modules) {
      if (m.target != s.load_name) continue;
      const auto it = plant.modules.find(m.name);
      if (it == plant.modules.end()) continue;
      auto declares = [&](const char* n) {
        return std::any_of(m.observables.begin(), m.observables.end(), [&](const plugin::ObservableSpec& o) { return o.name == n; });
      };
      if (declares("in_contact")) s.contacts.push_back({&plant.world.force(it->second), "in_contact"});
      else if (declares("contact_force")) s.contacts.push_back({&plant.world.force(it->second), "contact_force"});
    }
  }
  // The windows: the actions they name, by their index in the run spec.
  for (const CheckWindowSpec& w : spec.lift.windows) {
    State::Window win;
    win.during = w.during;
    std::string names;
    for (const std::string& id : w.actions) {
      const auto a = std::find_if(spec.actions.begin(), spec.actions.end(), [&](const ActionSpec& x) { return x.id == id; });
      if (a == spec.actions.end()) throw CompileError(w.origin + "unknown action '" + id + "' in a window of the lift");
      win.actions.push_back(static_cast<std::size_t>(a - spec.actions.begin()));
      names += (names.empty() ? "" : ", ") + id;
    }
    s.windows.push_back(std::move(win));
    s.window_text.push_back((w.during ? "during " : "except during ") + names);
  }
  s.w_hook = s.window_of("hook_load");
  s.w_daf = s.window_of("DAF");
  s.w_share = s.window_of("share");
  s.w_tilt = s.window_of("tilt");
  s.w_sling = s.window_of("sling_load");
  s.w_slack = s.window_of("slack_sling");
  s.w_gap = s.window_of("clearance");
  s.w_effort = s.window_of("effort");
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
    x->energies.resize(s.bodies.size());
    x->kinetic.resize(s.bodies.size());
    x->slack.resize(s.wires.size());
    x->open.resize(s.windows.size());
  }
}

VerdictObserver::~VerdictObserver() = default;

void VerdictObserver::watch_actions(const std::vector<scenario::ActorPhase>* phases) { s_->phases = phases; }

void VerdictObserver::State::sample(double t, Snapshot& out) const {
  const mbd::World& w = plant.world;
  out.t = t;
  out.valid = true;
  for (std::size_t i = 0; i < hoists.size(); ++i) out.hooks[i] = hook(hoists[i]);
  for (std::size_t i = 0; i < slings.size(); ++i) out.slings[i] = slings[i].wire->total_tension();
  out.hanging = hanging();
  // Tilt either way up: a block turned over is level again.
  out.tilt = has_load ? std::acos(std::clamp(std::abs(w.body_rotation(load)(2, 2)), 0.0, 1.0)) : 0.0;
  for (std::size_t i = 0; i < gaps.size(); ++i) out.gaps[i] = distance_lower_bound(w, gaps[i].sa, gaps[i].sb);
  const mbd::Vec3 gvec = spec.gravity;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const BodyWatch& b = bodies[i];
    out.speeds[i] = w.point_velocity(b.body, mbd::Vec3::Zero()).norm();
    // Mechanical energy per kg: ½|v_c|² + ½ ωᵀ(R I Rᵀ)ω / m − g·x_c.
    const mbd::Mat3 R = w.body_rotation(b.body);
    const mbd::Vec3 vc = w.point_velocity(b.body, b.com);
    const mbd::Vec3 om =
        R.transpose() * mbd::angular_velocity_world(w.model(b.body.multibody), w.data(b.body.multibody), b.body.body);
    const double ek = b.mass > 0 ? 0.5 * vc.squaredNorm() + 0.5 * om.dot(b.inertia * om) / b.mass : 0.0;
    out.kinetic[i] = ek;
    out.energies[i] = ek - gvec.dot(w.point_position(b.body, b.com));
  }
  for (std::size_t k = 0; k < windows.size(); ++k) {
    bool under_way = false;
    if (phases != nullptr)
      for (const std::size_t a : windows[k].actions) {
        const scenario::ActorPhase p = (*phases)[a];
        under_way = under_way || (p != scenario::ActorPhase::kReady && p != scenario::ActorPhase::kEnd);
      }
    out.open[k] = under_way == windows[k].during ? 1 : 0;
  }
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
    if (open(x, w_hook)) hoists[i].load.max(x.hooks[i], t);
    if (open(x, w_daf)) hoists[i].daf_load.max(x.hooks[i], t);
    sum += x.hooks[i];
  }
  // The shares are judged while the load hangs: from lift-off to set-down.
  if (hoists.size() >= 2 && weight > 0 && x.hanging && sum > 0 && open(x, w_share))
    for (std::size_t i = 0; i < hoists.size(); ++i) hoists[i].share_of.max(x.hooks[i] / sum, t);
  // Slings.
  for (std::size_t i = 0; i < slings.size(); ++i) {
    Sling& sl = slings[i];
    const double T = x.slings[i];
    if (open(x, w_sling)) sl.load.max(T, t);
    if (T > sl.mbl && sl.over_mbl < 0) sl.over_mbl = t;
    if (x.hanging) {
      if (sl.static_tension < 0) sl.static_tension = T;
      if (open(x, w_slack)) sl.hanging_min.min(T, t);
    }
  }
  if (has_load && open(x, w_tilt)) tilt.max(x.tilt, t);
  if (open(x, w_effort))
    for (std::size_t i = 0; i < drives.size(); ++i) drives[i].effort.max(x.efforts[i], t);
  if (open(x, w_gap))
    for (std::size_t i = 0; i < gaps.size(); ++i) gaps[i].distance.min(x.gaps[i], t);
  // Built-in watches: slack onsets, speed and energy jumps.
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
    // Energy: forces of at most 10 g change a body's energy per kg by at most 10 g·v·dt in a
    // step (v: the larger of its speeds √(2 e_k) at the two ends); more than that, and more
    // than the energy of a metre's height, is a jump.
    const double e = x.energies[i], ek = x.kinetic[i];
    if (last_t >= 0 && b.energy_jump_time < 0) {
      const double dt = t - last_t, de = std::abs(e - b.energy);
      const double bound = 10 * kG0 * std::sqrt(2 * std::max(ek, b.kinetic)) * dt;
      if (dt > 0 && de > kG0 * 1.0 && de > bound)
        b.energy_jump_time = t, b.energy_jump = de, b.energy_jump_dt = dt, b.energy_jump_bound = bound;
    }
    b.speed = v;
    b.energy = e;
    b.kinetic = ek;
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
                   bool upper, int window = -1) {
    VerdictCheck c{std::move(name), std::move(subject), value, limit, std::move(unit), 0, time, "", ""};
    if (window >= 0) c.window = s.window_text[static_cast<std::size_t>(window)];
    const double scale = std::abs(limit) > 0 ? std::abs(limit) : 1.0;
    c.margin = (upper ? limit - value : value - limit) / scale;
    c.status = c.margin >= -1e-12 ? "PASS" : "FAIL";
    v.checks.push_back(std::move(c));
  };
  for (const auto& h : s.hoists) {
    check("static hook load x DAF", h.name, h.shl * s.daf, h.swl, "N", 0.0, true);
    if (h.load.seen) check("dynamic hook load", h.name, h.load.value, h.swl, "N", h.load.time, true, s.w_hook);
    if (h.daf_load.seen && h.shl > 0) check("DAF", h.name, h.daf_load.value / h.shl, s.daf, "1", h.daf_load.time, true, s.w_daf);
    if (h.share_of.seen)
      check("load share", h.name, h.share_of.value, h.share + s.share_tolerance, "1", h.share_of.time, true, s.w_share);
  }
  if (s.has_load && s.tilt.seen)
    check("block tilt", s.load_name, s.tilt.value * kDeg, s.tilt_limit * kDeg, "deg", s.tilt.time, true, s.w_tilt);
  for (const auto& sl : s.slings) {
    if (sl.load.seen) check("sling load", sl.name, sl.load.value, sl.mbl / sl.safety, "N", sl.load.time, true, s.w_sling);
    if (sl.hanging_min.seen && sl.static_tension > 0)
      check("slack sling", sl.name, sl.hanging_min.value, s.slack_fraction * sl.static_tension, "N", sl.hanging_min.time, false,
            s.w_slack);
    else
      v.warnings.push_back({"slack_sling", sl.name, 0.0,
                            sl.static_tension > 0
                                ? "slack sling not checked: its window never opened while the load hung"
                                : "slack sling not checked: the sling never carried a static tension while the load hung"});
    if (sl.over_mbl >= 0)
      v.warnings.push_back({"over_mbl", sl.name, sl.over_mbl, "tension above the MBL (" + text(sl.mbl) + " N)"});
  }
  for (const auto& d : s.drives)
    if (d.effort.seen)
      check(d.winch != nullptr ? "winch line pull" : "joint effort", d.name, d.effort.value, d.capacity, d.unit, d.effort.time, true,
            s.w_effort);
  for (const auto& gap : s.gaps)
    if (gap.distance.seen)
      check("clearance", gap.a + " - " + gap.b, gap.distance.value, gap.min, "m", gap.distance.time, false, s.w_gap);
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
  for (const auto& b : s.bodies)
    if (b.energy_jump_time >= 0)
      v.warnings.push_back({"energy_jump", b.name, b.energy_jump_time,
                            "energy changed by " + text(b.energy_jump) + " J/kg in one step of " + text(b.energy_jump_dt) +
                                " s (forces of 10 g could change it by " + text(b.energy_jump_bound) +
                                " J/kg): the step may be too large for a stiff contact or a drive starting at once"});
  v.warnings.insert(v.warnings.end(), s.guards.begin(), s.guards.end());
  const bool fail = std::any_of(v.checks.begin(), v.checks.end(), [](const VerdictCheck& c) { return c.status == "FAIL"; });
  const bool warn = std::any_of(v.checks.begin(), v.checks.end(), [](const VerdictCheck& c) { return c.status == "WARN"; });
  v.status = fail ? "FAIL" : warn ? "WARN" : "PASS";
  return v;
}

}  // namespace scn::runtime
