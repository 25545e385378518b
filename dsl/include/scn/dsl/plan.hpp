#pragma once
// Dry run without dynamics: earliest start of every action (time trigger; `&` = latest
// predecessor end, `|` = earliest; plus the interval) and a kinematic duration estimate
// (distance to the target over the rate), from the initial state and the planned end
// states of earlier actions. Past an event whose time depends on the state (an action's
// end on a state condition, a guard firing) the later actions are planned relative to it:
// start = the event + known durations and intervals (`anchor`, `start_after`, `end_after`).
#include <optional>
#include <string>
#include <vector>

#include "scn/dsl/ir.hpp"
#include "scn/dsl/manifests.hpp"

namespace scn::dsl {

struct PlannedAction {
  std::string id;
  std::string title;
  std::string actor_kind;
  std::string target;
  bool can_start = true;               // false: the trigger can never fire
  std::optional<double> trigger_time;  // [s] when the trigger fires; empty = unknown (state)
  std::optional<double> start;         // trigger_time + interval [s]
  std::optional<double> duration;      // [s]; empty = unknown (state condition)
  std::optional<double> end;           // [s]
  // Kinematics of the driven observable, when the kind drives one.
  std::optional<double> value_at_start;  // SI
  std::optional<double> value_at_end;    // SI
  std::optional<double> rate;            // SI per second
  std::optional<double> target_value;    // SI, from `reaches`
  std::string driven;                    // e.g. "J1.angle"
  std::string binding_predecessor;       // the predecessor that fixes the start (critical path)
  std::string note;                      // why something is unknown or unreachable
  bool unreachable = false;
  SourceLoc until_loc;                   // the condition the note is about
  // Relative to a state-dependent event, when the start is not known in absolute time:
  std::string anchor;                    // "A2.end" (an action's end), "G1.fired" (a guard)
  std::optional<double> start_after;     // [s] after the anchor
  std::optional<double> end_after;       // [s] after the anchor
  std::string end_event;                 // "A2.end" when the start is known and the duration is not
};

/// The state-dependent events the plan is relative to, in order of first use.
struct PlanEvent {
  std::string name;          // "A2.end", "G1.fired"
  double earliest = 0;       // [s] a lower bound of its time (the action's start; a guard's hold)
  std::optional<double> span;  // [s] latest end of the actions planned relative to it
  std::vector<std::string> critical_path;  // the chain after it that fixes that end
};

struct Plan {
  std::vector<PlannedAction> actions;   // in declaration order
  std::optional<double> total;          // latest known end [s]
  /// The chain of predecessors that fixes the latest end (state-dependent events taken at
  /// their earliest), through guards and events: A1, A2, A3 when A3 waits for A2's state end.
  std::vector<std::string> critical_path;
  std::vector<PlanEvent> events;
  /// When the latest end is relative to an event: that event and the time after it.
  std::string total_after_event;
  std::optional<double> total_after;
  /// Actions whose end is not known even relative to one event, and that no later action is
  /// planned after (they end on the state, or wait for several such ends): the total is then
  /// a lower bound.
  std::vector<std::string> open_ended;
  const PlannedAction* find(const std::string& id) const;
};

Plan make_plan(const Document& doc, const ManifestRegistry& manifests);

// Table, text Gantt chart, total and critical path.
std::string plan_text(const Plan& plan);
std::string plan_json(const Plan& plan);
// Actor graph for Graphviz: actions as boxes, `&`/`|` collectors, guard and interrupt edges.
std::string plan_dot(const Document& doc, const Plan& plan);

}  // namespace scn::dsl
