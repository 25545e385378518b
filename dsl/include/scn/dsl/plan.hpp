#pragma once
// Dry run without dynamics: earliest start of every action (time trigger; `&` = latest
// predecessor end, `|` = earliest; plus the interval) and a kinematic duration estimate
// (distance to the target over the rate), from the initial state and the planned end
// states of earlier actions.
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
};

struct Plan {
  std::vector<PlannedAction> actions;   // in declaration order
  std::optional<double> total;          // latest known end [s]
  std::vector<std::string> critical_path;
  const PlannedAction* find(const std::string& id) const;
};

Plan make_plan(const Document& doc, const ManifestRegistry& manifests);

// Table, text Gantt chart, total and critical path.
std::string plan_text(const Plan& plan);
std::string plan_json(const Plan& plan);
// Actor graph for Graphviz: actions as boxes, `&`/`|` collectors, guard and interrupt edges.
std::string plan_dot(const Document& doc, const Plan& plan);

}  // namespace scn::dsl
