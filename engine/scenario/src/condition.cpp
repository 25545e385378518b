#include "scn/scenario/condition.hpp"

#include <algorithm>

namespace scn::scenario {

using Op = Condition::Op;

bool Condition::is_relation() const {
  switch (op) {
    case Op::lt: case Op::le: case Op::gt: case Op::ge:
    case Op::eq: case Op::ne: case Op::reaches: case Op::elapsed:
      return true;
    default:
      return false;
  }
}

std::vector<const Condition*> Condition::relations() const {
  std::vector<const Condition*> out;
  std::vector<const Condition*> todo{this};  // iterative: deep trees must not overflow the stack
  while (!todo.empty()) {
    const Condition* c = todo.back();
    todo.pop_back();
    if (c->is_relation()) {
      out.push_back(c);
      continue;
    }
    for (auto it = c->args.rbegin(); it != c->args.rend(); ++it) todo.push_back(&*it);
  }
  return out;
}

std::size_t Condition::size() const {
  std::size_t n = 1;
  for (const Condition& a : args) n += a.size();
  return n;
}

namespace {

int reach_direction(const Condition& r, const ConditionContext& ctx) {
  if (ctx.reach_directions != nullptr) {
    for (const auto& [rel, d] : *ctx.reach_directions) {
      if (rel == &r) return d;
    }
  }
  return 1;
}

}  // namespace

double value(const Condition& c, const ConditionContext& ctx) {
  switch (c.op) {
    case Op::constant: return c.value;
    case Op::observable: return ctx.observable(c.observable);
    case Op::time: return ctx.time;
    case Op::neg: return -value(c.args[0], ctx);
    case Op::add: return value(c.args[0], ctx) + value(c.args[1], ctx);
    case Op::sub: return value(c.args[0], ctx) - value(c.args[1], ctx);
    case Op::mul: return value(c.args[0], ctx) * value(c.args[1], ctx);
    case Op::div: return value(c.args[0], ctx) / value(c.args[1], ctx);
    default: return truth(c, ctx) ? 1.0 : 0.0;
  }
}

double relation_gap(const Condition& r, const ConditionContext& ctx) {
  if (r.op == Op::elapsed) return ctx.time - ctx.start_time - r.value;
  return value(r.args[0], ctx) - value(r.args[1], ctx);
}

int rising_sense(const Condition& r, const ConditionContext& ctx) {
  switch (r.op) {
    case Op::lt: case Op::le: return -1;
    case Op::eq: case Op::ne: return 0;
    case Op::reaches: return reach_direction(r, ctx);
    default: return 1;  // >, ≥, elapsed
  }
}

bool truth(const Condition& c, const ConditionContext& ctx) {
  if (&c == ctx.fired) return true;
  if (&c == ctx.unfired) return false;
  switch (c.op) {
    case Op::lt: return value(c.args[0], ctx) < value(c.args[1], ctx);
    case Op::le: return value(c.args[0], ctx) <= value(c.args[1], ctx);
    case Op::gt: return value(c.args[0], ctx) > value(c.args[1], ctx);
    case Op::ge: return value(c.args[0], ctx) >= value(c.args[1], ctx);
    case Op::eq: return value(c.args[0], ctx) == value(c.args[1], ctx);
    case Op::ne: return value(c.args[0], ctx) != value(c.args[1], ctx);
    case Op::reaches: return relation_gap(c, ctx) * reach_direction(c, ctx) >= 0.0;
    case Op::elapsed: return relation_gap(c, ctx) >= 0.0;
    case Op::all_done: return ctx.plan != nullptr && ctx.outcomes != nullptr && all_done(*ctx.plan, *ctx.outcomes);
    case Op::and_: return truth(c.args[0], ctx) && truth(c.args[1], ctx);
    case Op::or_: return truth(c.args[0], ctx) || truth(c.args[1], ctx);
    case Op::not_: return !truth(c.args[0], ctx);
    default: return value(c, ctx) != 0.0;
  }
}

namespace {

bool possible(const ScenarioPlan& plan, const std::vector<ActionOutcome>& outcomes, const TriggerExpr& t,
              std::vector<char>& visiting);

bool can_start(const ScenarioPlan& plan, const std::vector<ActionOutcome>& outcomes, std::size_t i,
               std::vector<char>& visiting) {
  if (visiting[i]) return false;  // a cycle of waits: none of them can start
  visiting[i] = 1;
  const bool r = possible(plan, outcomes, plan.actions[i].trigger, visiting);
  visiting[i] = 0;
  return r;
}

bool possible(const ScenarioPlan& plan, const std::vector<ActionOutcome>& outcomes, const TriggerExpr& t,
              std::vector<char>& visiting) {
  switch (t.kind) {
    case TriggerExpr::Kind::kTime:
    case TriggerExpr::Kind::kGuard: return true;
    case TriggerExpr::Kind::kAction: {
      const auto j = static_cast<std::size_t>(t.ref);
      const ActionOutcome o = outcomes[j];
      if (o == ActionOutcome::kDone || o == ActionOutcome::kRunning) return true;
      if (o == ActionOutcome::kInterrupted) return false;
      return can_start(plan, outcomes, j, visiting);
    }
    case TriggerExpr::Kind::kAll:
      return std::all_of(t.args.begin(), t.args.end(),
                         [&](const TriggerExpr& a) { return possible(plan, outcomes, a, visiting); });
    case TriggerExpr::Kind::kAny:
      return std::any_of(t.args.begin(), t.args.end(),
                         [&](const TriggerExpr& a) { return possible(plan, outcomes, a, visiting); });
  }
  return false;
}

}  // namespace

bool can_still_start(const ScenarioPlan& plan, const std::vector<ActionOutcome>& outcomes, std::size_t i) {
  std::vector<char> visiting(plan.actions.size(), 0);
  return can_start(plan, outcomes, i, visiting);
}

bool all_done(const ScenarioPlan& plan, const std::vector<ActionOutcome>& outcomes) {
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const ActionOutcome o = outcomes[i];
    if (o == ActionOutcome::kDone || o == ActionOutcome::kInterrupted) continue;
    if (o == ActionOutcome::kRunning) return false;
    if (can_still_start(plan, outcomes, i)) return false;
  }
  return true;
}

}  // namespace scn::scenario
