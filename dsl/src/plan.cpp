// Kinematic dry run (see plan.hpp). Actions are settled in order of their start time with a
// heap, so that the value of a joint or wire at an action's start is the planned end value of
// the latest earlier action on it, or the initial state.
#include "scn/dsl/plan.hpp"

#include <algorithm>
#include <unordered_set>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <queue>
#include <sstream>

#include "scn/dsl/manifests.hpp"
#include "scn/dsl/text.hpp"

namespace scn::dsl {

const PlannedAction* Plan::find(const std::string& id) const {
  for (const auto& a : actions)
    if (a.id == id) return &a;
  return nullptr;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Value of a trigger: pending (a predecessor is not settled), unknown (state-dependent), a time
// — absolute, or relative to a state-dependent event (`anchor`).
struct TriggerValue {
  enum class State { pending, unknown, known, never } state = State::unknown;
  double time = 0;
  std::string anchor;   // empty: `time` is absolute; else `time` is after this event
  std::string binding;  // action (or guard) that fixes the time
};

// What a driven target's value is from a time on (the history of a joint or wire).
struct Mark {
  std::string anchor;           // empty: absolute time
  double time = 0;              // [s] (after the anchor)
  std::optional<double> value;  // nullopt: unknown from here (a drive with a state-dependent end)
};

std::string fmt(double v, int precision = 3) {
  std::ostringstream ss;
  ss.setf(std::ios::fixed);
  ss.precision(precision);
  ss << v;
  std::string s = ss.str();
  while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
    const bool dot = s.back() == '.';
    s.pop_back();
    if (dot) break;
  }
  return s;
}

// SI value in the unit an engineer reads: deg for angles, m for lengths, m/min and deg/min.
std::string show(double si, Dimension dim) {
  namespace d = plugin::dim;
  if (dim == d::angle) return fmt(si * 180 / std::numbers::pi) + " deg";
  if (dim == d::length) return fmt(si) + " m";
  if (dim == d::angular_velocity) return fmt(si * 180 / std::numbers::pi * 60) + " deg/min";
  if (dim == d::velocity) return fmt(si * 60) + " m/min";
  if (dim == d::time) return fmt(si) + " s";
  return fmt(si) + " " + dim.str();
}

class Planner {
 public:
  Planner(const Document& doc, const ManifestRegistry& manifests) : doc_(doc), manifests_(manifests) {}

  Plan run() {
    const auto& acts = doc_.scenario.actions;
    plan_.actions.resize(acts.size());
    for (std::size_t i = 0; i < acts.size(); ++i) {
      index_[acts[i].id] = i;
      auto& p = plan_.actions[i];
      p.id = acts[i].id;
      p.title = acts[i].title;
      p.actor_kind = acts[i].actor_kind;
      p.target = acts[i].target;
    }
    for (const auto& g : doc_.scenario.guards) earliest_[g.id + ".fired"] = g.hold;
    live_fixpoint();
    settle_all();
    double total = 0;
    std::size_t last = acts.size();
    for (std::size_t i = 0; i < acts.size(); ++i)
      if (plan_.actions[i].end && *plan_.actions[i].end >= total) {
        if (last == acts.size() || *plan_.actions[i].end > total) last = i;
        total = *plan_.actions[i].end;
      }
    if (last != acts.size()) plan_.total = total;
    // The latest end as far as known: absolute ends, and relative ones with their event at
    // its earliest.
    double latest = -kInf;
    std::size_t tail = acts.size();
    for (std::size_t i = 0; i < acts.size(); ++i) {
      const PlannedAction& p = plan_.actions[i];
      std::optional<double> e;
      if (p.end) e = *p.end;
      else if (p.end_after) e = earliest(p.anchor) + *p.end_after;
      if (e && *e > latest + 1e-9) {
        latest = *e;
        tail = i;
      }
    }
    // Open-ended: no end, not even after one event, and no later action planned after it (one
    // pass over the anchors, so a plan of 10 000 actions stays linear).
    std::unordered_set<std::string> anchors;
    for (const PlannedAction& p : plan_.actions)
      if (!p.anchor.empty()) anchors.insert(p.anchor);
    for (const PlannedAction& p : plan_.actions)
      if (!p.end && !p.end_after && (p.end_event.empty() || !anchors.count(p.end_event))) plan_.open_ended.push_back(p.id);
    if (tail != acts.size()) {
      plan_.critical_path = chain(tail, "");
      if (!plan_.actions[tail].end) {
        plan_.total_after_event = plan_.actions[tail].anchor;
        plan_.total_after = plan_.actions[tail].end_after;
      }
    }
    // Per event: how long the actions planned after it take, and their chain.
    for (PlanEvent& ev : plan_.events) {
      std::size_t last_after = acts.size();
      for (std::size_t i = 0; i < acts.size(); ++i) {
        const PlannedAction& p = plan_.actions[i];
        if (p.anchor != ev.name || !p.end_after) continue;
        if (!ev.span || *p.end_after > *ev.span + 1e-9) {
          ev.span = *p.end_after;
          last_after = i;
        }
      }
      if (last_after != acts.size()) ev.critical_path = chain(last_after, ev.name);
    }
    return plan_;
  }

  // The chain of binding predecessors that ends with action i: back to t = 0, or to the
  // action (or guard) whose state-dependent end is `stop_at` (empty: all the way).
  std::vector<std::string> chain(std::size_t i, const std::string& stop_at) const {
    const auto& acts = doc_.scenario.actions;
    std::vector<std::string> out;
    for (;;) {
      out.insert(out.begin(), acts[i].id);
      if (!stop_at.empty() && plan_.actions[i].end_event == stop_at) break;
      const std::string& b = plan_.actions[i].binding_predecessor;
      const auto it = index_.find(b);
      if (it == index_.end()) {
        if (!b.empty()) out.insert(out.begin(), b);  // a guard
        break;
      }
      if (std::find(out.begin(), out.end(), acts[it->second].id) != out.end()) break;
      i = it->second;
    }
    return out;
  }

 private:
  // Least fixpoint of "can start": time and guard atoms can fire, an action atom when that
  // action can start. What is left out can never start.
  void live_fixpoint() {
    const auto& acts = doc_.scenario.actions;
    std::vector<bool> live(acts.size(), false);
    std::function<bool(const Trigger&)> eval = [&](const Trigger& t) -> bool {
      switch (t.kind) {
        case Trigger::Kind::time: return true;
        case Trigger::Kind::guard: return true;
        case Trigger::Kind::action: {
          const auto it = index_.find(t.ref);
          return it != index_.end() && live[it->second];
        }
        case Trigger::Kind::all:
          return !t.args.empty() && std::all_of(t.args.begin(), t.args.end(), eval);
        case Trigger::Kind::any:
          return std::any_of(t.args.begin(), t.args.end(), eval);
      }
      return false;
    };
    // One sweep in file order, then a worklist: an action that turns live re-checks only the
    // actions that wait for it (repeated sweeps were O(n^2) on a chain written backwards).
    std::vector<std::vector<std::size_t>> dependents(acts.size());
    for (std::size_t i = 0; i < acts.size(); ++i) {
      std::vector<std::size_t> refs;
      collect_refs(acts[i].trigger, refs);
      for (const std::size_t r : refs) dependents[r].push_back(i);
    }
    std::deque<std::size_t> work;
    std::vector<bool> queued(acts.size(), false);
    auto turned_live = [&](std::size_t i) {
      live[i] = true;
      for (const std::size_t d : dependents[i])
        if (!live[d] && !queued[d]) {
          queued[d] = true;
          work.push_back(d);
        }
    };
    for (std::size_t i = 0; i < acts.size(); ++i)
      if (!live[i] && eval(acts[i].trigger)) turned_live(i);
    while (!work.empty()) {
      const std::size_t i = work.front();
      work.pop_front();
      queued[i] = false;
      if (!live[i] && eval(acts[i].trigger)) turned_live(i);
    }
    for (std::size_t i = 0; i < acts.size(); ++i) plan_.actions[i].can_start = live[i];
  }

  TriggerValue eval(const Trigger& t, bool force) const {
    TriggerValue v;
    switch (t.kind) {
      case Trigger::Kind::time:
        v.state = TriggerValue::State::known;
        v.time = t.time;
        return v;
      case Trigger::Kind::guard:  // fires at a state-dependent time: later times are relative to it
        v.state = TriggerValue::State::known;
        v.anchor = t.ref + ".fired";
        v.binding = t.ref;
        return v;
      case Trigger::Kind::action: {
        const auto it = index_.find(t.ref);
        if (it == index_.end() || !plan_.actions[it->second].can_start) {
          v.state = TriggerValue::State::never;
          return v;
        }
        if (!settled_[it->second]) {
          v.state = force ? TriggerValue::State::unknown : TriggerValue::State::pending;
          return v;
        }
        const auto& p = plan_.actions[it->second];
        v.binding = t.ref;
        if (p.end) {
          v.state = TriggerValue::State::known;
          v.time = *p.end;
        } else if (p.end_after) {
          v.state = TriggerValue::State::known;
          v.anchor = p.anchor;
          v.time = *p.end_after;
        } else if (!p.end_event.empty()) {
          v.state = TriggerValue::State::known;
          v.anchor = p.end_event;
        }
        return v;
      }
      case Trigger::Kind::all: {
        // Latest predecessor end; unknown if any is unknown. Relative ends must share one
        // event, and the absolute ones must come before its earliest time plus the offset.
        TriggerValue acc, rel;
        acc.state = TriggerValue::State::known;
        acc.time = -kInf;
        rel.time = -kInf;
        bool mixed = false;
        for (const auto& a : t.args) {
          const TriggerValue x = eval(a, force);
          if (x.state == TriggerValue::State::never) return x;
          if (x.state == TriggerValue::State::pending) acc.state = TriggerValue::State::pending;
          else if (x.state == TriggerValue::State::unknown && acc.state != TriggerValue::State::pending)
            acc.state = TriggerValue::State::unknown;
          else if (x.state == TriggerValue::State::known && !x.anchor.empty()) {
            if (!rel.anchor.empty() && rel.anchor != x.anchor) mixed = true;
            rel.anchor = x.anchor;
            if (x.time > rel.time) {
              rel.time = x.time;
              rel.binding = x.binding;
            }
          } else if (x.state == TriggerValue::State::known && x.time > acc.time) {
            acc.time = x.time;
            acc.binding = x.binding;
          }
        }
        if (t.args.empty()) acc.state = TriggerValue::State::never;
        if (acc.state != TriggerValue::State::known || rel.anchor.empty()) return acc;
        if (mixed || acc.time > earliest(rel.anchor) + rel.time + 1e-9) {
          acc.state = TriggerValue::State::unknown;
          return acc;
        }
        rel.state = TriggerValue::State::known;
        return rel;
      }
      case Trigger::Kind::any: {
        // Earliest alternative whose time is known; state-dependent ones are assumed later.
        // Relative alternatives count only when no absolute one is known, and only when they
        // share one event.
        TriggerValue acc, rel;
        acc.state = TriggerValue::State::never;
        acc.time = kInf;
        rel.time = kInf;
        bool pending = false, unknown = false, mixed = false;
        for (const auto& a : t.args) {
          const TriggerValue x = eval(a, force);
          if (x.state == TriggerValue::State::pending) pending = true;
          if (x.state == TriggerValue::State::unknown) unknown = true;
          if (x.state == TriggerValue::State::known && !x.anchor.empty()) {
            if (!rel.anchor.empty() && rel.anchor != x.anchor) mixed = true;
            rel.anchor = x.anchor;
            if (x.time < rel.time) {
              rel.time = x.time;
              rel.binding = x.binding;
            }
          } else if (x.state == TriggerValue::State::known && x.time < acc.time) {
            acc.state = TriggerValue::State::known;
            acc.time = x.time;
            acc.binding = x.binding;
          }
        }
        if (pending) acc.state = TriggerValue::State::pending;
        else if (acc.state == TriggerValue::State::never && !rel.anchor.empty()) {
          if (mixed) return TriggerValue{};  // unknown
          rel.state = TriggerValue::State::known;
          return rel;
        } else if (acc.state == TriggerValue::State::never && unknown)
          acc.state = TriggerValue::State::unknown;
        return acc;
      }
    }
    return v;
  }

  void collect_refs(const Trigger& t, std::vector<std::size_t>& out) const {
    if (t.kind == Trigger::Kind::action)
      if (const auto it = index_.find(t.ref); it != index_.end()) out.push_back(it->second);
    for (const auto& a : t.args) collect_refs(a, out);
  }

  void settle_all() {
    const auto& acts = doc_.scenario.actions;
    const std::size_t n = acts.size();
    settled_.assign(n, false);
    std::vector<std::vector<std::size_t>> dependents(n);
    // Unsettled predecessors that can start: a trigger is pending while any is left, so it is
    // evaluated again only when the count reaches zero (a 10 000-way join was O(n^2)).
    std::vector<std::size_t> waiting(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::size_t> refs;
      collect_refs(acts[i].trigger, refs);
      for (const std::size_t r : refs)
        if (plan_.actions[r].can_start) {
          dependents[r].push_back(i);
          ++waiting[i];
        }
    }
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
    std::vector<bool> queued(n, false);
    auto try_queue = [&](std::size_t i, bool force) {
      if (settled_[i] || queued[i]) return;
      const TriggerValue v = eval(acts[i].trigger, force);
      if (v.state == TriggerValue::State::pending) return;
      queued[i] = true;
      const double start = v.state == TriggerValue::State::known ? v.time + acts[i].interval : kInf;
      heap.emplace(start, i);
    };
    for (std::size_t i = 0; i < n; ++i) try_queue(i, false);
    std::size_t cursor = 0;
    std::size_t done = 0;
    while (done < n) {
      if (heap.empty()) {
        // Stalled by a cycle: settle the first unsettled action with what is known.
        while (cursor < n && (settled_[cursor] || queued[cursor])) ++cursor;
        if (cursor == n) break;
        try_queue(cursor, true);
        continue;
      }
      const std::size_t i = heap.top().second;
      heap.pop();
      settle(i, eval(acts[i].trigger, true));
      settled_[i] = true;
      ++done;
      for (const std::size_t dep : dependents[i])
        if (--waiting[dep] == 0) try_queue(dep, false);
    }
  }

  // Initial value of a joint coordinate or wire length.
  std::optional<double> initial(const Action& a) const {
    if (a.target_kind == TargetKind::joint) {
      for (const auto& s : doc_.model.init.joints)
        if (s.joint == a.target && s.position) return *s.position;
      return 0.0;
    }
    if (a.target_kind == TargetKind::wire) {
      for (const auto& s : doc_.model.init.wires)
        if (s.wire == a.target) return s.length;
      if (const Wire* w = doc_.model.wire(a.target)) return w->length0;
    }
    return std::nullopt;
  }

  bool is_driven(const Action& a, const Expr& obs) const {
    if (obs.op != Expr::Op::observable || obs.target != a.target) return false;
    if (a.target_kind == TargetKind::joint) return obs.observable == "angle" || obs.observable == "position";
    if (a.target_kind == TargetKind::wire) return obs.observable == "length";
    return false;
  }

  // Duration of an end condition from the action's start; nullopt = state-dependent.
  std::optional<double> duration(const Action& a, PlannedAction& p, const Expr& e, bool& unreachable,
                                 std::string& why, SourceLoc& why_loc) const {
    switch (e.op) {
      case Expr::Op::elapsed: return e.value;
      case Expr::Op::gt: case Expr::Op::ge:
        if (e.args[0].op == Expr::Op::time && e.args[1].op == Expr::Op::constant && p.start)
          return std::max(0.0, e.args[1].value - *p.start);
        break;
      case Expr::Op::reaches: {
        const Expr& obs = e.args[0];
        const Expr& target = e.args[1];
        if (!is_driven(a, obs) || target.op != Expr::Op::constant) break;
        p.target_value = target.value;
        if (!p.rate) break;
        const std::string what = obs.target + "." + obs.observable;
        if (*p.rate == 0) {
          unreachable = true;
          why = "the rate is zero";
          why_loc = e.args[0].loc;
          return std::nullopt;
        }
        if (!p.value_at_start) break;
        const double dist = target.value - *p.value_at_start;
        if (dist == 0) {
          unreachable = true;
          why = "the target is already met when the action starts (" + what + " = " + show(target.value, obs.dim) + ")";
          why_loc = e.args[0].loc;
          return std::nullopt;
        }
        if ((dist > 0) != (*p.rate > 0)) {
          unreachable = true;
          why = what + " is " + show(*p.value_at_start, obs.dim) + " when " + a.id + " starts and the rate " +
                show(*p.rate, obs.dim / plugin::dim::time) + " moves it away from " + show(target.value, obs.dim);
          why_loc = e.args[0].loc;
          return std::nullopt;
        }
        return dist / *p.rate;
      }
      case Expr::Op::or_: {
        bool u0 = false, u1 = false;
        std::string w0, w1;
        SourceLoc l0, l1;
        const auto x = duration(a, p, e.args[0], u0, w0, l0);
        const auto y = duration(a, p, e.args[1], u1, w1, l1);
        if (u0 && u1) {
          unreachable = true;
          why = w0;
          why_loc = l0;
          return std::nullopt;
        }
        if (x && y) return std::min(*x, *y);
        // The known side bounds the duration; a state-dependent side may end it sooner.
        if ((x && !u1) || (y && !u0)) p.note = "may end earlier on a state condition";
        return x ? x : y;
      }
      case Expr::Op::and_: {
        const auto x = duration(a, p, e.args[0], unreachable, why, why_loc);
        const auto y = duration(a, p, e.args[1], unreachable, why, why_loc);
        if (unreachable) return std::nullopt;
        if (x && y) return std::max(*x, *y);
        return std::nullopt;
      }
      default: break;
    }
    return std::nullopt;
  }

  void settle(std::size_t i, const TriggerValue& tv) {
    const Action& a = doc_.scenario.actions[i];
    PlannedAction& p = plan_.actions[i];
    if (!p.can_start) {
      p.note = "never starts";
      return;
    }
    if (tv.state == TriggerValue::State::known && tv.anchor.empty()) {
      p.trigger_time = tv.time;
      p.start = tv.time + a.interval;
      p.binding_predecessor = tv.binding;
    } else if (tv.state == TriggerValue::State::known) {
      p.anchor = tv.anchor;
      p.start_after = tv.time + a.interval;
      p.binding_predecessor = tv.binding;
      use_event(tv.anchor);
    } else {
      p.note = "start depends on state";
    }
    const plugin::ActorManifest* m = manifests_.actor(a.actor_kind);
    if (m) p.rate = driven_rate(*m, a, doc_.model);
    if (m && !m->driven_observable.empty() && !a.target.empty()) {
      p.driven = a.target + "." + (a.target_kind == TargetKind::wire ? "length"
                                   : doc_.model.joint(a.target) &&
                                           doc_.model.joint(a.target)->kind == JointKind::prismatic
                                       ? "position"
                                       : "angle");
      p.value_at_start = value_at(a, p);
    }
    bool unreachable = false;
    std::string why;
    SourceLoc why_loc;
    if (a.until) p.duration = duration(a, p, *a.until, unreachable, why, why_loc);
    if (unreachable) {
      p.unreachable = true;
      p.note = why;
      p.until_loc = why_loc;
      p.duration.reset();
    }
    if (p.start && p.duration) p.end = *p.start + *p.duration;
    if (p.start_after && p.duration) p.end_after = *p.start_after + *p.duration;
    if (p.value_at_start && p.rate && p.duration) p.value_at_end = *p.value_at_start + *p.rate * *p.duration;
    if (!p.unreachable && !p.duration && (p.start || p.start_after)) {  // its end is an event of its own
      p.end_event = a.id + ".end";
      earliest_[p.end_event] = p.start ? *p.start : earliest(p.anchor) + *p.start_after;
    }
    if (!p.driven.empty()) {  // what the target's value is from here on
      if (p.value_at_end && (p.end || p.end_after)) history_[a.target].push_back({p.end ? "" : p.anchor, p.end ? *p.end : *p.end_after, p.value_at_end});
      else if (p.start || p.start_after) history_[a.target].push_back({p.start ? "" : p.anchor, p.start ? *p.start : *p.start_after, std::nullopt});
    }
    if (!p.unreachable && !p.duration && p.note.empty())
      p.note = p.end_event.empty() ? "duration depends on state" : "duration depends on state (event " + p.end_event + ")";
    if (!p.anchor.empty() && p.note.empty()) p.note = "after " + p.anchor + " (its time depends on state)";
  }

  double earliest(const std::string& event) const {
    const auto it = earliest_.find(event);
    return it == earliest_.end() ? 0.0 : it->second;
  }

  void use_event(const std::string& name) {
    for (const PlanEvent& e : plan_.events)
      if (e.name == name) return;
    plan_.events.push_back({name, earliest(name), std::nullopt, {}});
  }

  // The driven target's value when the action starts: the latest mark on it that surely comes
  // before (absolute marks, or marks after the same event), else the initial state; unknown
  // when the order cannot be told (a mark after another event, an absolute mark that may come
  // later than a relative start) or the latest mark is a drive with a state-dependent end.
  std::optional<double> value_at(const Action& a, const PlannedAction& p) const {
    if (!p.start && !p.start_after) return std::nullopt;
    const auto it = history_.find(a.target);
    if (it == history_.end()) return initial(a);
    const double lb = p.start ? *p.start : earliest(p.anchor) + *p.start_after;
    const Mark* abs_latest = nullptr;
    const Mark* rel_latest = nullptr;
    for (const Mark& m : it->second) {
      if (m.anchor.empty()) {
        if (p.start ? m.time > *p.start + 1e-9 : m.time > lb + 1e-9) {
          if (p.start) continue;  // after this start
          return std::nullopt;    // may be before or after a relative start
        }
        if (!abs_latest || m.time >= abs_latest->time) abs_latest = &m;
      } else {
        if (p.start || m.anchor != p.anchor) return std::nullopt;  // order unknown
        if (m.time > *p.start_after + 1e-9) continue;
        if (!rel_latest || m.time >= rel_latest->time) rel_latest = &m;
      }
    }
    if (rel_latest) {
      if (abs_latest && abs_latest->time > earliest(p.anchor) + rel_latest->time + 1e-9) return std::nullopt;
      return rel_latest->value;
    }
    if (abs_latest) return abs_latest->value;
    return initial(a);
  }

  const Document& doc_;
  const ManifestRegistry& manifests_;
  Plan plan_;
  std::map<std::string, std::size_t> index_;
  std::vector<bool> settled_;
  std::map<std::string, std::vector<Mark>> history_;
  std::map<std::string, double> earliest_;  // each state-dependent event's earliest time [s]
};

}  // namespace

Plan make_plan(const Document& doc, const ManifestRegistry& manifests) { return Planner(doc, manifests).run(); }

namespace {

// Time unit for a table: minutes when the plan is long, seconds otherwise.
struct TimeUnit {
  double scale;
  const char* name;
};
TimeUnit time_unit(const Plan& plan) {
  if (plan.total && *plan.total >= 600) return {60, "min"};
  return {1, "s"};
}

std::string pad(std::string s, std::size_t w) {
  if (s.size() < w) s.append(w - s.size(), ' ');
  return s;
}

Dimension driven_dim(const std::string& driven) {
  return driven.size() > 6 && driven.compare(driven.size() - 6, 6, ".angle") == 0 ? plugin::dim::angle : plugin::dim::length;
}

}  // namespace

std::string plan_text(const Plan& plan) {
  const TimeUnit tu = time_unit(plan);
  auto t = [&](const std::optional<double>& v) { return v ? fmt(*v / tu.scale, 2) : std::string("?"); };
  auto after = [&](const std::string& anchor, const std::optional<double>& v) {
    return v ? anchor + "+" + fmt(*v / tu.scale, 2) : std::string("?");
  };
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"id", "actor", "target", std::string("start [") + tu.name + "]", std::string("end [") + tu.name + "]",
                  std::string("duration [") + tu.name + "]", "motion", "note"});
  for (const auto& a : plan.actions) {
    std::string motion;
    if (!a.driven.empty() && a.value_at_start) {
      const Dimension dd = driven_dim(a.driven);
      motion = a.driven + " " + show(*a.value_at_start, dd) + " -> " +
               (a.value_at_end ? show(*a.value_at_end, dd) : a.target_value ? show(*a.target_value, dd) + "?" : "?");
    }
    const bool rel = !a.anchor.empty();
    rows.push_back({a.id, a.actor_kind, a.target.empty() ? "-" : a.target,
                    !a.can_start ? "never" : rel ? after(a.anchor, a.start_after) : t(a.start),
                    rel ? after(a.anchor, a.end_after) : t(a.end), t(a.duration), motion, a.note});
  }
  std::vector<std::size_t> w(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) w[c] = std::max(w[c], r[c].size());
  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) line += pad(r[c], c + 1 == r.size() ? 0 : w[c] + 2);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  // Gantt: one row per action over [0, total].
  constexpr int width = 60;
  const double total = plan.total.value_or(0);
  out += "\n";
  std::size_t idw = 2;
  for (const auto& a : plan.actions) idw = std::max(idw, a.id.size());
  for (const auto& a : plan.actions) {
    std::string bar(width, ' ');
    if (a.start && total > 0) {
      const int s = std::min(width - 1, static_cast<int>(std::floor(*a.start / total * width)));
      const int e = a.end ? static_cast<int>(std::ceil(*a.end / total * width)) : width;
      for (int c = std::max(0, s); c < std::min(width, std::max(e, s + 1)); ++c) bar[static_cast<std::size_t>(c)] = a.end ? '#' : '?';
    }
    out += pad(a.id, idw) + " |" + bar + "|\n";
  }
  out += pad("", idw) + " 0" + std::string(width - 1, ' ') + t(plan.total) + " " + tu.name + "\n";
  // After each state-dependent event: the actions planned relative to it, on their own axis.
  for (const PlanEvent& ev : plan.events) {
    if (!ev.span || *ev.span <= 0) continue;
    out += "\nafter " + ev.name + " (its time depends on the state; at the earliest " + fmt(ev.earliest / tu.scale, 2) +
           " " + tu.name + "):\n";
    for (const auto& a : plan.actions) {
      if (a.anchor != ev.name || !a.start_after) continue;
      std::string bar(width, ' ');
      const int s = std::min(width - 1, static_cast<int>(std::floor(*a.start_after / *ev.span * width)));
      const int e = a.end_after ? static_cast<int>(std::ceil(*a.end_after / *ev.span * width)) : width;
      for (int c = std::max(0, s); c < std::min(width, std::max(e, s + 1)); ++c) bar[static_cast<std::size_t>(c)] = a.end_after ? '#' : '?';
      out += pad(a.id, idw) + " |" + bar + "|\n";
    }
    const std::string zero = " " + ev.name;
    out += pad("", idw) + zero + std::string(static_cast<std::size_t>(std::max(1, width + 1 - static_cast<int>(zero.size()))), ' ') +
           "+" + t(ev.span) + " " + tu.name + "\n";
  }
  out += "\n";
  if (plan.total_after) {
    out += "total duration: " + plan.total_after_event + " + " + fmt(*plan.total_after, 2) + " s (" + plan.total_after_event +
           " depends on the state)\n";
  } else {
    out += "total duration: " + (plan.total ? fmt(*plan.total, 2) + " s (" + fmt(*plan.total / 60, 2) + " min)" : std::string("unknown")) + "\n";
  }
  if (!plan.open_ended.empty()) {
    std::string ids;
    for (const auto& id : plan.open_ended) ids += (ids.empty() ? "" : ", ") + id;
    out += "  at least: the ends of " + ids + " are not known before the run (state conditions)\n";
  }
  std::string cp;
  for (const auto& id : plan.critical_path) cp += (cp.empty() ? "" : " -> ") + id;
  out += "critical path: " + (cp.empty() ? std::string("-") : cp) + "\n";
  for (const PlanEvent& ev : plan.events) {
    if (ev.critical_path.empty()) continue;
    std::string c;
    for (const auto& id : ev.critical_path) c += (c.empty() ? "" : " -> ") + id;
    out += "after " + ev.name + ": " + fmt(ev.span.value_or(0), 2) + " s, critical path " + c + "\n";
  }
  return out;
}

std::string plan_json(const Plan& plan) {
  nlohmann::ordered_json root;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
  for (const auto& a : plan.actions) {
    nlohmann::ordered_json j;
    j["id"] = a.id;
    j["title"] = a.title;
    j["actor"] = a.actor_kind;
    j["target"] = a.target;
    j["can_start"] = a.can_start;
    j["start_s"] = opt(a.start);
    j["end_s"] = opt(a.end);
    j["duration_s"] = opt(a.duration);
    j["driven"] = a.driven;
    j["value_at_start"] = opt(a.value_at_start);
    j["value_at_end"] = opt(a.value_at_end);
    j["rate"] = opt(a.rate);
    j["after"] = a.binding_predecessor;
    j["unreachable"] = a.unreachable;
    j["note"] = a.note;
    j["anchor"] = a.anchor;
    j["start_after_s"] = opt(a.start_after);
    j["end_after_s"] = opt(a.end_after);
    j["end_event"] = a.end_event;
    list.push_back(j);
  }
  root["actions"] = list;
  root["total_s"] = opt(plan.total);
  if (plan.total_after) root["total_after"] = {{"event", plan.total_after_event}, {"seconds", *plan.total_after}};
  root["open_ended"] = plan.open_ended;
  root["critical_path"] = plan.critical_path;
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const PlanEvent& ev : plan.events)
    events.push_back({{"event", ev.name}, {"earliest_s", ev.earliest}, {"span_s", opt(ev.span)}, {"critical_path", ev.critical_path}});
  root["events"] = events;
  return json_text(root) + "\n";
}

std::string plan_dot(const Document& doc, const Plan& plan) {
  std::string out = "digraph scenario {\n  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n";
  out += "  start [shape=circle, label=\"start\"];\n";
  auto q = [](const std::string& s) { return "\"" + s + "\""; };
  for (const auto& a : doc.scenario.actions) {
    const PlannedAction* p = plan.find(a.id);
    std::string label = a.id + (a.title.empty() ? "" : "\\n" + a.title) + "\\n" + a.actor_kind +
                        (a.target.empty() ? "" : " " + a.target);
    if (p && p->start) label += "\\n" + fmt(*p->start, 1) + " s .. " + (p->end ? fmt(*p->end, 1) : std::string("?")) + " s";
    out += "  " + q(a.id) + " [shape=box, style=rounded, label=" + q(label) + "];\n";
  }
  for (const auto& g : doc.scenario.guards)
    out += "  " + q(g.id) + " [shape=diamond, label=" + q(g.id + (g.hold > 0 ? "\\nhold " + fmt(g.hold) + " s" : "")) + "];\n";
  int collector = 0;
  // Edges into `node` from the trigger tree: `&` and `|` become collector nodes (the paper's
  // normal actors), drawn as bars.
  std::function<std::string(const Trigger&)> source = [&](const Trigger& t) -> std::string {
    switch (t.kind) {
      case Trigger::Kind::time: {
        const std::string id = "t" + std::to_string(collector++);
        out += "  " + id + " [shape=plaintext, label=" + q("at " + fmt(t.time) + " s") + "];\n";
        out += "  start -> " + id + " [style=dotted];\n";
        return id;
      }
      case Trigger::Kind::action:
      case Trigger::Kind::guard: return q(t.ref);
      case Trigger::Kind::all:
      case Trigger::Kind::any: {
        const std::string id = "c" + std::to_string(collector++);
        out += "  " + id + " [shape=box, height=0.1, width=0.4, style=filled, fillcolor=black, fontcolor=white, label=" +
               q(t.kind == Trigger::Kind::all ? "&" : "|") + "];\n";
        for (const auto& a : t.args) out += "  " + source(a) + " -> " + id + ";\n";
        return id;
      }
    }
    return "start";
  };
  for (const auto& a : doc.scenario.actions) {
    const std::string from = source(a.trigger);
    out += "  " + from + " -> " + q(a.id) + (a.interval > 0 ? " [label=" + q("+" + fmt(a.interval) + " s") + "]" : "") + ";\n";
  }
  for (const auto& g : doc.scenario.guards)
    for (const auto& i : g.interrupts)
      out += "  " + q(g.id) + " -> " + q(i) + " [style=dashed, color=red, label=\"interrupt\"];\n";
  out += "}\n";
  return out;
}

}  // namespace scn::dsl
