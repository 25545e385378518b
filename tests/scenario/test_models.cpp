// The scenario manager's DEVS models over an analytic plant: coordinates that move at the
// rate an actor sets, with end conditions "coordinate reaches target" whose crossing times
// are known exactly. Checks the paper's Actor / Executor / Generator / Integrator behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scn/scenario/models.hpp"

using namespace scn::scenario;
using scn::devs::kInfinity;

namespace {

struct ToyAction {
  std::string id;
  TriggerExpr trigger;
  Time interval = 0.0;
  int coord = 0;        // which coordinate it drives
  double rate = 0.0;    // units per second
  double target = 0.0;  // end condition: coordinate reaches target
};

// q̇_c = Σ rates of the actions driving c. advance() locates the first crossing exactly.
class ToyHost final : public ScenarioHost {
 public:
  explicit ToyHost(std::vector<ToyAction> actions, int n_coords = 2)
      : actions_(std::move(actions)), q_(static_cast<std::size_t>(n_coords), 0.0),
        active_(actions_.size(), false), begin_(actions_.size(), -1.0), end_(actions_.size(), -1.0),
        outcome_(actions_.size(), ActionOutcome::kNotStarted) {}

  std::optional<double> guard_level;  // guard 0 holds while q[0] >= guard_level
  std::vector<Time> records;
  int acts = 0;

  void actor_begin(ActionIndex a, Time t) override {
    active_[idx(a)] = true;
    begin_[idx(a)] = t;
    outcome_[idx(a)] = ActionOutcome::kRunning;
    EXPECT_NEAR(t, t_, 1e-12) << "the plant must be at the actor's time";
  }
  void actor_act(ActionIndex, Time t, Time) override {
    ++acts;
    EXPECT_NEAR(t, t_, 1e-12) << "Act() must see the plant at its own time";
  }
  bool actor_check(ActionIndex a, Time) override {
    const ToyAction& x = actions_[idx(a)];
    return std::abs(q_[static_cast<std::size_t>(x.coord)] - x.target) < 1e-9;
  }
  void actor_end(ActionIndex a, Time t, ActionOutcome o) override {
    active_[idx(a)] = false;
    end_[idx(a)] = t;
    outcome_[idx(a)] = o;
  }
  // At the located crossing itself the crossing decides (as the runtime's host does): up
  // holds, down does not, whatever q0 rounds to.
  bool guard_holds(std::int32_t, Time t) override {
    if (guard_crossing && guard_crossing->first == t) return guard_crossing->second;
    return guard_level && q_[0] >= *guard_level;
  }
  void guard_fired(std::int32_t, Time t) override { guard_time = t; }
  bool stop_holds(Time) override { return false; }
  void record(Time t) override { records.push_back(t); }

  AdvanceOutcome advance(Time t_end) override {
    if (t_end <= t_) return {t_, {}};
    Time t_hit = t_end;
    std::vector<EventHit> hits;
    auto consider = [&](Time t, EventHit h) {
      if (t > t_ + 1e-15 && t < t_hit - 1e-15) {
        t_hit = t;
        hits.clear();
      }
      if (t > t_ + 1e-15 && std::abs(t - t_hit) <= 1e-15) hits.push_back(h);
    };
    for (std::size_t a = 0; a < actions_.size(); ++a) {
      if (!active_[a]) continue;
      const ToyAction& x = actions_[a];
      const double rate = rate_of(x.coord);
      if (rate != 0.0) consider(t_ + (x.target - q_[static_cast<std::size_t>(x.coord)]) / rate,
                                EventHit{EventHit::Owner::kActor, static_cast<std::int32_t>(a), true});
    }
    if (guard_level && rate_of(0) != 0.0) {
      consider(t_ + (*guard_level - q_[0]) / rate_of(0), EventHit{EventHit::Owner::kGuard, 0, rate_of(0) > 0});
    }
    for (const EventHit& h : hits)
      if (h.owner == EventHit::Owner::kGuard) guard_crossing = std::make_pair(t_hit, h.rising);
    for (std::size_t c = 0; c < q_.size(); ++c) q_[c] += rate_of(static_cast<int>(c)) * (t_hit - t_);
    t_ = t_hit;
    return {t_, hits};
  }

  double rate_of(int c) const {
    double r = 0;
    for (std::size_t a = 0; a < actions_.size(); ++a) {
      if (active_[a] && actions_[a].coord == c) r += actions_[a].rate;
    }
    return r;
  }
  static std::size_t idx(ActionIndex a) { return static_cast<std::size_t>(a); }

  std::vector<ToyAction> actions_;
  std::vector<double> q_;
  std::vector<bool> active_;
  std::vector<Time> begin_, end_;
  std::vector<ActionOutcome> outcome_;
  Time t_ = 0.0;
  Time guard_time = -1.0;
  std::optional<std::pair<Time, bool>> guard_crossing;  // time and direction of the last one
};

TriggerExpr at(Time t) { return TriggerExpr{TriggerExpr::Kind::kTime, t, -1, {}}; }
TriggerExpr after(int a) { return TriggerExpr{TriggerExpr::Kind::kAction, 0, a, {}}; }
TriggerExpr after_guard(int g) { return TriggerExpr{TriggerExpr::Kind::kGuard, 0, g, {}}; }
TriggerExpr all(std::vector<TriggerExpr> v) { return TriggerExpr{TriggerExpr::Kind::kAll, 0, -1, std::move(v)}; }
TriggerExpr any(std::vector<TriggerExpr> v) { return TriggerExpr{TriggerExpr::Kind::kAny, 0, -1, std::move(v)}; }

ScenarioPlan plan_of(const std::vector<ToyAction>& actions, Time dt, Time macro = 1.0) {
  ScenarioPlan p;
  for (const ToyAction& a : actions) p.actions.push_back(ActionPlan{a.id, a.trigger, a.interval, dt});
  p.max_macro_step = macro;
  return p;
}

// Section 5.1: actors 1 and 2 at the same angular speed to 45° and 30°, actor 3 after both
// turns joint 0 a further 90°. At 3°/s: actor 2 ends at 10 s, actor 1 at 15 s, actor 3 at 45 s.
std::vector<ToyAction> double_pendulum() {
  return {{"A1", at(0), 0.0, 0, 3.0, 45.0},
          {"A2", at(0), 0.0, 1, 3.0, 30.0},
          {"A3", all({after(0), after(1)}), 0.0, 0, 3.0, 135.0}};
}

}  // namespace

TEST(Scenario, DoublePendulumOrderAndExactEndTimes) {
  auto actions = double_pendulum();
  ToyHost host(actions);
  Runner runner(plan_of(actions, 0.7), host);  // Δt = 0.7 s: ends are not on the poll grid
  runner.start();
  EXPECT_EQ(runner.run(), Runner::End::kAllEnded);
  EXPECT_DOUBLE_EQ(host.begin_[0], 0.0);
  EXPECT_DOUBLE_EQ(host.begin_[1], 0.0);
  EXPECT_NEAR(host.end_[1], 10.0, 1e-9);
  EXPECT_NEAR(host.end_[0], 15.0, 1e-9);
  EXPECT_NEAR(host.begin_[2], 15.0, 1e-9);
  EXPECT_NEAR(host.end_[2], 45.0, 1e-9);
  for (auto o : host.outcome_) EXPECT_EQ(o, ActionOutcome::kDone);
  EXPECT_EQ(runner.elements().generator->generated(), 3u);
  EXPECT_NEAR(host.q_[0], 135.0, 1e-9);
  EXPECT_GT(host.acts, 40);  // polled every 0.7 s while acting
}

TEST(Scenario, TableThreeTriggersAndIntervals) {
  // Table 3's trigger structure with 1 min intervals; rates give durations 5, 8, 3, 2, 4, 6 s.
  const Time m = 60.0;
  std::vector<ToyAction> a = {{"A1", at(0), 0, 0, 1.0, 5.0},       {"A2", at(0), 0, 1, 1.0, 8.0},
                              {"A3", all({after(0), after(1)}), m, 2, 1.0, 3.0},
                              {"A4", after(2), m, 0, -1.0, 3.0},    {"A5", after(2), m, 1, -1.0, 4.0},
                              {"A6", all({after(3), after(4)}), m, 2, 1.0, 9.0}};
  ToyHost host(a, 3);
  Runner runner(plan_of(a, 0.25), host);
  runner.start();
  EXPECT_EQ(runner.run(), Runner::End::kAllEnded);
  EXPECT_NEAR(host.end_[0], 5, 1e-9);
  EXPECT_NEAR(host.end_[1], 8, 1e-9);
  EXPECT_NEAR(host.begin_[2], 8 + m, 1e-9);  // 1 min after the later of A1 and A2
  EXPECT_NEAR(host.end_[2], 11 + m, 1e-9);
  EXPECT_NEAR(host.begin_[3], 11 + 2 * m, 1e-9);
  EXPECT_NEAR(host.begin_[4], 11 + 2 * m, 1e-9);
  EXPECT_NEAR(host.end_[3], 13 + 2 * m, 1e-9);
  EXPECT_NEAR(host.end_[4], 15 + 2 * m, 1e-9);
  EXPECT_NEAR(host.begin_[5], 15 + 3 * m, 1e-9);  // 1 min after the later of A4 and A5
  EXPECT_NEAR(host.end_[5], 21 + 3 * m, 1e-9);
}

TEST(Scenario, OrTriggerTakesTheFirstAndTimeTriggerWaits) {
  std::vector<ToyAction> a = {{"A", at(2.0), 0, 0, 1.0, 3.0},     // 2 → 5
                              {"B", at(0), 0, 1, 1.0, 10.0},      // 0 → 10
                              {"C", any({after(0), after(1)}), 0.5, 0, 1.0, 4.0}};
  ToyHost host(a);
  Runner runner(plan_of(a, 1.0), host);
  runner.start();
  runner.run();
  EXPECT_NEAR(host.begin_[0], 2.0, 1e-12);
  EXPECT_NEAR(host.begin_[2], 5.5, 1e-9);  // after A (the first), plus the interval
}

TEST(Scenario, GuardInterruptsARunningActionAndTriggersAnother) {
  // A drives q0 up to 10; the guard holds once q0 >= 4 for 1 s, interrupts A and starts E.
  std::vector<ToyAction> a = {{"A", at(0), 0, 0, 1.0, 10.0}, {"E", after_guard(0), 0, 1, 1.0, 2.0}};
  ToyHost host(a);
  host.guard_level = 4.0;
  ScenarioPlan plan = plan_of(a, 0.3);
  plan.guards.push_back(GuardPlan{"overload", 1.0, {0}});
  Runner runner(plan, host);
  runner.start();
  EXPECT_EQ(runner.run(), Runner::End::kAllEnded);
  EXPECT_NEAR(host.guard_time, 5.0, 1e-9);
  EXPECT_EQ(host.outcome_[0], ActionOutcome::kInterrupted);
  EXPECT_NEAR(host.end_[0], 5.0, 1e-9);
  EXPECT_NEAR(host.q_[0], 5.0, 1e-9);
  EXPECT_NEAR(host.begin_[1], 5.0, 1e-9);
  EXPECT_EQ(host.outcome_[1], ActionOutcome::kDone);
  EXPECT_TRUE(runner.elements().guards[0]->has_fired());
}

TEST(Scenario, ActionThatCanNeverStartEndsTheScenario) {
  // B waits for A, which is interrupted: B can never start, and the run ends.
  std::vector<ToyAction> a = {{"A", at(0), 0, 0, 1.0, 10.0}, {"B", after(0), 0, 1, 1.0, 2.0}};
  ToyHost host(a);
  host.guard_level = 1.0;
  ScenarioPlan plan = plan_of(a, 0.5);
  plan.guards.push_back(GuardPlan{"g", 0.0, {0}});
  Runner runner(plan, host);
  runner.start();
  EXPECT_EQ(runner.run(), Runner::End::kAllEnded);
  EXPECT_EQ(host.outcome_[1], ActionOutcome::kNotStarted);
  EXPECT_NEAR(runner.time(), 1.0, 1e-9);
}

TEST(Scenario, PauseAndResumeGiveTheSameRun) {
  auto actions = double_pendulum();
  ToyHost straight(actions);
  ScenarioPlan plan = plan_of(actions, 0.7);
  plan.record_interval = 0.5;
  {
    Runner r(plan, straight);
    r.start();
    r.run();
  }
  ToyHost paused(actions);
  Runner r(plan, paused);
  r.start();
  EXPECT_EQ(r.run(12.3), Runner::End::kUntil);
  r.pause();
  EXPECT_EQ(r.run(), Runner::End::kPaused);
  EXPECT_EQ(r.elements().executor->phase(), ExecutorPhase::kPause);
  EXPECT_FALSE(r.elements().integrator->solving());
  const Time t_pause = r.time();
  r.start();  // resume
  EXPECT_EQ(r.run(), Runner::End::kAllEnded);
  EXPECT_DOUBLE_EQ(t_pause, 12.3);
  EXPECT_EQ(paused.begin_, straight.begin_);
  EXPECT_EQ(paused.end_, straight.end_);
  EXPECT_EQ(paused.records, straight.records);
  ASSERT_FALSE(straight.records.empty());
  EXPECT_DOUBLE_EQ(straight.records[3], 1.5);  // samples at k·Δ exactly
}

TEST(Scenario, StopFromOutsideEndsTheRun) {
  auto actions = double_pendulum();
  ToyHost host(actions);
  Runner r(plan_of(actions, 0.7), host);
  r.start();
  r.run(3.0);
  r.stop();
  EXPECT_EQ(r.run(), Runner::End::kStopped);
  EXPECT_EQ(host.outcome_[0], ActionOutcome::kRunning);  // the summary says it was running
  EXPECT_TRUE(r.elements().executor->stopped());
}

TEST(Scenario, EndConditionAlreadyTrueEndsTheActionInTheSameInstant) {
  std::vector<ToyAction> a = {{"A", at(2.0), 0, 0, 1.0, 0.0}, {"B", after(0), 0, 1, 1.0, 1.0}};
  ToyHost host(a);
  Runner r(plan_of(a, 0.5), host);
  r.start();
  EXPECT_EQ(r.run(), Runner::End::kAllEnded);
  EXPECT_DOUBLE_EQ(host.begin_[0], 2.0);
  EXPECT_DOUBLE_EQ(host.end_[0], 2.0);  // not one Δt later
  EXPECT_DOUBLE_EQ(host.begin_[1], 2.0);
  EXPECT_EQ(host.acts, 2);  // B polled twice in its 1 s (Δt = 0.5), A never
}

TEST(Scenario, InterruptOfAnActionThatIsNotRunningDoesNothing) {
  // The guard fires at t = 4 while B is still in its interval (WAIT until 5): B runs anyway.
  std::vector<ToyAction> a = {{"A", at(0), 0, 0, 1.0, 6.0}, {"B", at(0), 5.0, 1, 1.0, 1.0}};
  ToyHost host(a);
  host.guard_level = 4.0;
  ScenarioPlan plan = plan_of(a, 0.5);
  plan.guards.push_back(GuardPlan{"g", 0.0, {1}});
  Runner r(plan, host);
  r.start();
  r.run();
  EXPECT_NEAR(host.guard_time, 4.0, 1e-9);
  EXPECT_EQ(host.outcome_[1], ActionOutcome::kDone);
  EXPECT_NEAR(host.begin_[1], 5.0, 1e-9);
}

TEST(Scenario, GuardReArmsAfterItsConditionWasFalse) {
  // q0 goes up through 4, down through 4, up through 4 again: the guard fires twice.
  std::vector<ToyAction> a = {{"Up", at(0), 0, 0, 1.0, 6.0},
                              {"Down", after(0), 0, 0, -1.0, 2.0},
                              {"Again", after(1), 0, 0, 1.0, 5.0}};
  ToyHost host(a);
  host.guard_level = 4.0;
  ScenarioPlan plan = plan_of(a, 0.5);
  plan.guards.push_back(GuardPlan{"g", 0.0, {}});
  Runner r(plan, host);
  r.start();
  r.run();
  EXPECT_EQ(r.elements().guards[0]->fire_count(), 2);
  // Up crosses 4 at t = 4; Down (6 → 2, t = 6..10) crosses it falling at t = 8; Again
  // (2 → 5 from t = 10) crosses it rising at t = 12.
  EXPECT_NEAR(host.guard_time, 12.0, 1e-9);
}
