#pragma once
// The scenario manager's DEVS models (Ku and Ha 2016, section 4.3):
//
//   Actor              READY, WAIT, ACT, CHECK, SEND, END      inputs trigger_*, interrupt, event; output done
//   ScenarioGenerator  IDLE, GEN                               input start; output action
//   Executor           IDLE, READY, PLAY, PAUSING, PAUSE, STOPPING   input control; outputs start, stop, result
//   Integrator         IDLE, SOLVE                             input trigger; outputs result, events
//
// plus the language's state-triggered elements: Guard (a condition that holds, optionally for
// a hold time, interrupts actions and triggers others), StopWatch (the scenario's stop
// condition), Timer (a time trigger) and Supervisor (ends the scenario when no action can run
// any more). make_overall_model() couples them as the paper's overall coupled model.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scn/devs/devs.hpp"
#include "scn/scenario/host.hpp"

namespace scn::scenario {

/// A message between scenario elements: who sent it.
struct Signal {
  std::int32_t source = -1;
  friend std::ostream& operator<<(std::ostream& os, const Signal& s) { return os << s.source; }
};

/// The Executor's control input.
enum class Control : std::uint8_t { kStart, kPause, kStop };
std::ostream& operator<<(std::ostream& os, Control c);
std::ostream& operator<<(std::ostream& os, const EventHit& h);

/// Start trigger of an action: time atoms, the end (done) of an action, a guard firing;
/// kAll is `&`, kAny is `|`. Atoms latch: once fired they stay true.
struct TriggerExpr {
  enum class Kind : std::uint8_t { kTime, kAction, kGuard, kAll, kAny };
  Kind kind = Kind::kTime;
  Time time = 0.0;          // kTime
  std::int32_t ref = -1;    // kAction: action index; kGuard: guard index
  std::vector<TriggerExpr> args;
};

struct ActionPlan {
  std::string id;
  TriggerExpr trigger;
  Time interval = 0.0;      // WAIT: delay after the trigger fires
  Time dt = 0.1;            // ACT: the unit time step Δt
};

struct GuardPlan {
  std::string id;
  Time hold = 0.0;                     // the condition must hold this long
  std::vector<std::int32_t> interrupts;  // action indices
};

struct ScenarioPlan {
  std::vector<ActionPlan> actions;
  std::vector<GuardPlan> guards;
  bool has_stop = false;
  Time max_macro_step = 0.1;   // longest integration between two Integrator transitions
  Time record_interval = 0.0;  // > 0: the host records the plant at 0, Δ, 2Δ, …
};

enum class ActorPhase : std::uint8_t { kReady, kWait, kAct, kCheck, kSend, kEnd };
const char* to_string(ActorPhase p);

class Actor final : public devs::Atomic {
 public:
  Actor(ActionIndex index, const ActionPlan& plan, ScenarioHost& host);

  /// The input port for the end of action `a` / the firing of guard `g` / time atom k.
  devs::InPort<Signal>* action_trigger(std::int32_t a) const;
  devs::InPort<Signal>* guard_trigger(std::int32_t g) const;
  devs::InPort<Signal>* time_trigger(std::size_t k) const;
  const std::vector<Time>& time_atoms() const { return times_; }

  devs::InPort<Signal>& interrupt;
  devs::InPort<EventHit>& event;
  devs::OutPort<Signal>& done;
  devs::OutPort<Signal>& ended;  // done or interrupted: for the Supervisor

  [[nodiscard]] ActorPhase phase() const noexcept { return phase_; }
  [[nodiscard]] ActionIndex index() const noexcept { return index_; }
  [[nodiscard]] bool finished() const noexcept { return finished_; }

 private:
  void delta_int() override;
  void delta_ext(Time e) override;
  void output() override;
  Time ta() const override { return sigma_; }
  bool trigger_holds(const TriggerExpr& e) const;
  void collect_atoms(const TriggerExpr& e);

  ActionIndex index_;
  ActionPlan plan_;
  ScenarioHost& host_;
  ActorPhase phase_ = ActorPhase::kReady;
  Time sigma_ = devs::kInfinity;
  bool finished_ = false;
  bool interrupted_ = false;
  std::vector<std::pair<std::int32_t, devs::InPort<Signal>*>> action_ports_, guard_ports_;
  std::vector<devs::InPort<Signal>*> time_ports_;
  std::vector<Time> times_;
  std::vector<std::int32_t> fired_actions_, fired_guards_;
  std::vector<Time> fired_times_;
};

/// Fires once at an absolute time into the trigger ports of the actions that start then.
class Timer final : public devs::Atomic {
 public:
  Timer(std::string name, Time at, Time now);
  devs::OutPort<Signal>& fire;

 private:
  void delta_int() override { sigma_ = devs::kInfinity; }
  void delta_ext(Time) override {}
  void output() override { fire.emit(Signal{-1}); }
  Time ta() const override { return sigma_; }
  Time sigma_;
};

/// IDLE × start → GEN; GEN: one actor per transition (ta = 0) until the list is done.
class ScenarioGenerator final : public devs::Atomic {
 public:
  using Generate = std::function<void(ActionIndex)>;
  ScenarioGenerator(std::size_t n_actions, Generate generate);
  devs::InPort<Control>& start;
  devs::OutPort<Signal>& action;
  [[nodiscard]] std::size_t generated() const noexcept { return next_; }

 private:
  void delta_int() override;
  void delta_ext(Time e) override;
  void output() override;
  Time ta() const override { return generating_ ? 0.0 : devs::kInfinity; }
  std::size_t n_;
  Generate generate_;
  std::size_t next_ = 0;
  bool generating_ = false;
};

enum class ExecutorPhase : std::uint8_t { kIdle, kReady, kPlay, kPausing, kPause, kStopping };
const char* to_string(ExecutorPhase p);

/// What the overall model reports on its Result output.
struct ResultMsg {
  enum class Source : std::uint8_t { kExecutor, kIntegrator };
  Source source;
  Time time;
  ExecutorPhase phase;  // kExecutor
  friend std::ostream& operator<<(std::ostream& os, const ResultMsg& r) {
    return os << (r.source == Source::kExecutor ? to_string(r.phase) : "integrated") << "@" << r.time;
  }
};

class Executor final : public devs::Atomic {
 public:
  Executor();
  devs::InPort<Control>& control;
  devs::OutPort<Signal>& start;
  devs::OutPort<Signal>& stop;
  devs::OutPort<ResultMsg>& result;
  [[nodiscard]] ExecutorPhase phase() const noexcept { return phase_; }
  [[nodiscard]] bool stopped() const noexcept { return stopped_; }

 private:
  void delta_int() override;
  void delta_ext(Time e) override;
  void output() override;
  Time ta() const override;
  ExecutorPhase phase_ = ExecutorPhase::kIdle;
  bool stopped_ = false;  // went through STOPPING: the run is over
};

class Integrator final : public devs::Atomic {
 public:
  /// `horizon` returns the next event time of every other model (Simulator::horizon()).
  /// Events of action i go out on action_event(i) only, those of guards and the stop
  /// condition on `events`, so a located event costs O(1) however many actors there are.
  Integrator(ScenarioHost& host, Time max_macro_step, std::function<Time()> horizon, std::size_t n_actions);
  devs::InPort<Signal>& trigger_on;   // Executor.start
  devs::InPort<Signal>& trigger_off;  // Executor.stop
  devs::OutPort<ResultMsg>& result;
  devs::OutPort<EventHit>& events;
  [[nodiscard]] devs::OutPort<EventHit>& action_event(std::size_t i) { return *action_events_[i]; }
  [[nodiscard]] bool solving() const noexcept { return solving_; }
  [[nodiscard]] std::uint64_t advances() const noexcept { return advances_; }

 private:
  void delta_int() override;
  void delta_ext(Time e) override;
  void output() override;
  Time ta() const override { return solving_ ? sigma_ : devs::kInfinity; }
  ScenarioHost& host_;
  Time max_step_;
  std::function<Time()> horizon_;
  bool solving_ = false;
  Time sigma_ = 0.0;
  std::vector<devs::OutPort<EventHit>*> action_events_;
  std::vector<EventHit> hits_;  // located at reached_, reported there
  Time reached_ = 0.0;          // the plant's time after the last advance
  std::uint64_t advances_ = 0;
};

/// ARMED → (condition holds) HOLDING → (hold elapsed) FIRED; HOLDING → ARMED when the
/// condition stops holding; FIRED → ARMED once it has been false, so it can fire again.
class Guard final : public devs::Atomic {
 public:
  Guard(std::int32_t index, const GuardPlan& plan, ScenarioHost& host);
  devs::InPort<EventHit>& event;
  devs::InPort<Signal>& arm;  // Executor.start: evaluate the condition at the start
  devs::OutPort<Signal>& fired;
  [[nodiscard]] bool has_fired() const noexcept { return fire_count_ > 0; }
  [[nodiscard]] int fire_count() const noexcept { return fire_count_; }

 private:
  void delta_int() override;
  void delta_ext(Time e) override;
  void output() override { fired.emit(Signal{index_}); }
  Time ta() const override { return sigma_; }
  std::int32_t index_;
  GuardPlan plan_;
  ScenarioHost& host_;
  bool holding_ = false;
  bool fired_ = false;  // fired, and its condition has not been false since
  int fire_count_ = 0;
  Time sigma_ = devs::kInfinity;
};

/// Ends the scenario: when the stop condition holds, or when no action can start or run any
/// more (the Supervisor part), it sends Stop to the Executor.
class Supervisor final : public devs::Atomic {
 public:
  Supervisor(const ScenarioPlan& plan, ScenarioHost& host);
  devs::InPort<Signal>& ended;      // from every actor (source = action, finished or not)
  devs::InPort<Signal>& done;       // from every actor (done only)
  devs::InPort<Signal>& guard_fired;
  devs::InPort<EventHit>& event;    // the stop condition's state events
  devs::InPort<Signal>& armed;      // Executor.start
  devs::OutPort<Control>& control;  // to the Executor
  enum class Reason : std::uint8_t { kNone, kAllEnded, kStopCondition };
  [[nodiscard]] Reason reason() const noexcept { return reason_; }

 private:
  void delta_int() override { sigma_ = devs::kInfinity; }
  void delta_ext(Time e) override;
  void output() override { control.emit(Control::kStop); }
  Time ta() const override { return sigma_; }
  ScenarioPlan plan_;
  ScenarioHost& host_;
  std::vector<ActionOutcome> outcome_;
  std::vector<bool> guard_fired_;
  Reason reason_ = Reason::kNone;
  Time sigma_ = devs::kInfinity;
};

/// Samples the plant every `interval` (the Integrator stops exactly at these times because
/// they are part of its horizon).
class Sampler final : public devs::Atomic {
 public:
  Sampler(ScenarioHost& host, Time interval);
  [[nodiscard]] std::uint64_t samples() const noexcept { return k_; }

 private:
  void delta_int() override;
  void delta_ext(Time) override {}
  void output() override {}
  Time ta() const override;
  ScenarioHost& host_;
  Time interval_;
  std::uint64_t k_ = 0;  // samples taken; the next is at k_ · interval (no drift)
};

/// The overall coupled model ⟨X = {SimulationCtrl}, Y = {Result}, {Scenario, Scenario
/// Generator, Executor, Integrator}, EIC, EOC, IC, select⟩ of section 4.3.1, with
/// select = Scenario Generator, Executor, Scenario, Integrator.
struct ScenarioElements {
  devs::Coupled* root = nullptr;
  devs::InPort<Control>* simulation_ctrl = nullptr;
  devs::OutPort<ResultMsg>* result = nullptr;  // root output "result"
  ScenarioGenerator* generator = nullptr;
  Executor* executor = nullptr;
  devs::Coupled* scenario = nullptr;
  Integrator* integrator = nullptr;
  Supervisor* supervisor = nullptr;
  std::vector<Actor*> actors;  // by action index; null until the generator creates it
  std::vector<Guard*> guards;
};

struct OverallModel {
  std::unique_ptr<devs::Coupled> root;
  std::shared_ptr<ScenarioElements> elements;  // shared with the generator's callback
};

/// Builds the overall model. `horizon` must return the simulator's horizon() once the
/// simulator exists (the runtime binds it after constructing the Simulator).
OverallModel make_overall_model(const ScenarioPlan& plan, ScenarioHost& host,
                                std::function<Time()> horizon);

/// Drives the overall model: the C++ face of the Executor's control port.
class Runner {
 public:
  enum class End : std::uint8_t { kAllEnded, kStopCondition, kStopped, kUntil, kPaused, kNoEvents };
  static const char* to_string(End e);

  Runner(const ScenarioPlan& plan, ScenarioHost& host);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  /// Sends Control at the current time: start (or resume), pause, stop.
  void start();
  void pause();
  void stop();
  /// Steps until the Executor has stopped, it is paused, or the next event is after `until`.
  End run(Time until = devs::kInfinity);

  [[nodiscard]] Time time() const;
  [[nodiscard]] const ScenarioElements& elements() const { return *model_.elements; }
  [[nodiscard]] devs::Simulator& simulator() { return *sim_; }
  [[nodiscard]] Sampler* sampler() const { return sampler_; }

 private:
  void control(Control c);
  ScenarioPlan plan_;
  OverallModel model_;
  Sampler* sampler_ = nullptr;
  std::unique_ptr<devs::Simulator> sim_;
};

}  // namespace scn::scenario
