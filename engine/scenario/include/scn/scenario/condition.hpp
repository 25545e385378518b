#pragma once
// Conditions of a scenario (`until`, guards, `stop when`) as plain trees over observable ids,
// and the one rule for "can this action still start" — shared by the runtime, the Supervisor
// and `all done`, so that they cannot disagree.
//
// A condition is evaluated against a Context: the observables' current values (by id), the
// scenario time, the action whose `until` it is (start time, `reaches` directions) and the
// actions' outcomes (for `all done`). Relations (<, ≤, >, ≥, =, ≠, reaches, elapsed) are the
// atoms armed as state events: g = lhs − rhs (or t − start − duration for `elapsed`).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scn/scenario/host.hpp"
#include "scn/scenario/models.hpp"

namespace scn::scenario {

struct Condition {
  enum class Op : std::uint8_t {
    constant,    // value
    observable,  // observable id
    time,        // scenario time (s)
    elapsed,     // value seconds since the action started
    all_done,    // every action that can still start has ended
    neg, add, sub, mul, div,
    lt, le, gt, ge, eq, ne,
    reaches,     // args[0] crosses args[1] in the direction of motion at the action's start
    and_, or_, not_
  };
  Op op = Op::constant;
  double value = 0.0;
  std::int32_t observable = -1;
  std::vector<Condition> args;
  std::string origin;  // "file:line:col: " of the source, for messages (may be empty)

  [[nodiscard]] bool is_relation() const;
  /// The relations of this tree, in order (pointers into the tree).
  [[nodiscard]] std::vector<const Condition*> relations() const;
  /// Number of nodes (for limits and statistics).
  [[nodiscard]] std::size_t size() const;
};

/// What a condition needs to be evaluated.
struct ConditionContext {
  std::function<double(std::int32_t)> observable;  // current value of an observable id
  double time = 0.0;
  double start_time = 0.0;                          // of the action whose `until` this is
  /// `reaches` directions fixed when the action started: +1 rising, −1 falling.
  const std::vector<std::pair<const Condition*, int>>* reach_directions = nullptr;
  /// Action outcomes and plans, for `all done` (may be null when the tree has none).
  const std::vector<ActionOutcome>* outcomes = nullptr;
  const ScenarioPlan* plan = nullptr;
  /// A relation located as just crossed into truth: it holds here whatever rounding says.
  const Condition* fired = nullptr;
  /// A relation located as just crossed out of truth: it fails here whatever rounding says.
  const Condition* unfired = nullptr;
};

[[nodiscard]] double value(const Condition& c, const ConditionContext& ctx);
[[nodiscard]] bool truth(const Condition& c, const ConditionContext& ctx);
/// +1 when the relation `r` is made true by its g rising, −1 falling, 0 either (= and ≠).
[[nodiscard]] int rising_sense(const Condition& r, const ConditionContext& ctx);
/// g of a relation: lhs − rhs, or t − start − duration for `elapsed`.
[[nodiscard]] double relation_gap(const Condition& r, const ConditionContext& ctx);

/// Can action `i` still start, given the outcomes so far? Its trigger with time and guard
/// atoms always possible, an action atom possible when that action is done, running, or can
/// itself still start (not when it was interrupted); a cycle of waits cannot start.
[[nodiscard]] bool can_still_start(const ScenarioPlan& plan, const std::vector<ActionOutcome>& outcomes,
                                   std::size_t i);
/// Every action that can still start has ended: the meaning of `all done`.
[[nodiscard]] bool all_done(const ScenarioPlan& plan, const std::vector<ActionOutcome>& outcomes);

}  // namespace scn::scenario
