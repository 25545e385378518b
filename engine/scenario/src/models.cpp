#include "scn/scenario/models.hpp"

#include "scn/scenario/condition.hpp"

#include <algorithm>
#include <ostream>

namespace scn::scenario {

using devs::kInfinity;

const char* to_string(ActionOutcome o) {
  switch (o) {
    case ActionOutcome::kNotStarted: return "never started";
    case ActionOutcome::kRunning: return "running";
    case ActionOutcome::kDone: return "done";
    case ActionOutcome::kInterrupted: return "interrupted";
  }
  return "?";
}

const char* to_string(ActorPhase p) {
  switch (p) {
    case ActorPhase::kReady: return "READY";
    case ActorPhase::kWait: return "WAIT";
    case ActorPhase::kAct: return "ACT";
    case ActorPhase::kCheck: return "CHECK";
    case ActorPhase::kSend: return "SEND";
    case ActorPhase::kEnd: return "END";
  }
  return "?";
}

const char* to_string(ExecutorPhase p) {
  switch (p) {
    case ExecutorPhase::kIdle: return "IDLE";
    case ExecutorPhase::kReady: return "READY";
    case ExecutorPhase::kPlay: return "PLAY";
    case ExecutorPhase::kPausing: return "PAUSING";
    case ExecutorPhase::kPause: return "PAUSE";
    case ExecutorPhase::kStopping: return "STOPPING";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, Control c) {
  return os << (c == Control::kStart ? "start" : c == Control::kPause ? "pause" : "stop");
}

std::ostream& operator<<(std::ostream& os, const EventHit& h) {
  const char* owner = h.owner == EventHit::Owner::kActor ? "actor" : h.owner == EventHit::Owner::kGuard ? "guard" : "stop";
  return os << owner << " " << h.index << (h.rising ? " rising" : " falling");
}

// ---------------------------------------------------------------- Actor

Actor::Actor(ActionIndex index, const ActionPlan& plan, ScenarioHost& host)
    : devs::Atomic(plan.id),
      interrupt(add_in_port<Signal>("interrupt")),
      event(add_in_port<EventHit>("event")),
      done(add_out_port<Signal>("done")),
      ended(add_out_port<Signal>("ended")),
      index_(index),
      plan_(plan),
      host_(host) {
  collect_atoms(plan_.trigger);
}

void Actor::collect_atoms(const TriggerExpr& e) {
  switch (e.kind) {
    case TriggerExpr::Kind::kTime:
      time_ports_.push_back(&add_in_port<Signal>("at_" + std::to_string(times_.size())));
      times_.push_back(e.time);
      break;
    case TriggerExpr::Kind::kAction:
      if (!action_trigger(e.ref)) {
        action_ports_.emplace_back(e.ref, &add_in_port<Signal>("after_action_" + std::to_string(e.ref)));
      }
      break;
    case TriggerExpr::Kind::kGuard:
      if (!guard_trigger(e.ref)) {
        guard_ports_.emplace_back(e.ref, &add_in_port<Signal>("after_guard_" + std::to_string(e.ref)));
      }
      break;
    case TriggerExpr::Kind::kAll:
    case TriggerExpr::Kind::kAny:
      for (const TriggerExpr& a : e.args) collect_atoms(a);
      break;
  }
}

devs::InPort<Signal>* Actor::action_trigger(std::int32_t a) const {
  for (const auto& [ref, port] : action_ports_) {
    if (ref == a) return port;
  }
  return nullptr;
}

devs::InPort<Signal>* Actor::guard_trigger(std::int32_t g) const {
  for (const auto& [ref, port] : guard_ports_) {
    if (ref == g) return port;
  }
  return nullptr;
}

devs::InPort<Signal>* Actor::time_trigger(std::size_t k) const {
  return k < time_ports_.size() ? time_ports_[k] : nullptr;
}

bool Actor::trigger_holds(const TriggerExpr& e) const {
  auto has = [](const auto& v, auto x) { return std::find(v.begin(), v.end(), x) != v.end(); };
  switch (e.kind) {
    case TriggerExpr::Kind::kTime: return has(fired_times_, e.time);
    case TriggerExpr::Kind::kAction: return has(fired_actions_, e.ref);
    case TriggerExpr::Kind::kGuard: return has(fired_guards_, e.ref);
    case TriggerExpr::Kind::kAll:
      return std::all_of(e.args.begin(), e.args.end(), [&](const TriggerExpr& a) { return trigger_holds(a); });
    case TriggerExpr::Kind::kAny:
      return std::any_of(e.args.begin(), e.args.end(), [&](const TriggerExpr& a) { return trigger_holds(a); });
  }
  return false;
}

void Actor::delta_ext(Time e) {
  const Time t = last_time() + e;
  const bool interrupted = !interrupt.empty();
  switch (phase_) {
    case ActorPhase::kReady: {
      for (const auto& [ref, port] : action_ports_) {
        if (!port->empty()) fired_actions_.push_back(ref);
      }
      for (const auto& [ref, port] : guard_ports_) {
        if (!port->empty()) fired_guards_.push_back(ref);
      }
      for (std::size_t k = 0; k < time_ports_.size(); ++k) {
        if (!time_ports_[k]->empty()) fired_times_.push_back(times_[k]);
      }
      if (trigger_holds(plan_.trigger)) {
        phase_ = ActorPhase::kWait;
        sigma_ = plan_.interval;
      }
      return;
    }
    case ActorPhase::kWait:  // not running yet: an interrupt does nothing
      sigma_ -= e;
      return;
    case ActorPhase::kAct: {
      if (interrupted) {
        phase_ = ActorPhase::kSend;
        finished_ = false;
        interrupted_ = true;
        sigma_ = 0.0;
        return;
      }
      const bool mine = std::any_of(event.values().begin(), event.values().end(), [&](const EventHit& h) {
        return h.owner == EventHit::Owner::kActor && h.index == index_;
      });
      if (mine) {  // the end condition's state event was located now: Act() and Check() at once
        host_.actor_act(index_, t, e);
        finished_ = host_.actor_check(index_, t);
        phase_ = ActorPhase::kCheck;
        sigma_ = 0.0;
      } else {
        sigma_ -= e;
      }
      return;
    }
    case ActorPhase::kCheck:
      if (interrupted) {
        phase_ = ActorPhase::kSend;
        finished_ = false;
        interrupted_ = true;
      }
      sigma_ = 0.0;
      return;
    case ActorPhase::kSend:
    case ActorPhase::kEnd:
      sigma_ = phase_ == ActorPhase::kSend ? 0.0 : kInfinity;
      return;
  }
}

void Actor::delta_int() {
  const Time t = next_time();
  switch (phase_) {
    case ActorPhase::kWait:
      phase_ = ActorPhase::kAct;
      host_.actor_begin(index_, t);
      // An end condition that already holds when the action starts ends it in this instant.
      finished_ = host_.actor_check(index_, t);
      if (finished_) {
        phase_ = ActorPhase::kCheck;
        sigma_ = 0.0;
      } else {
        sigma_ = plan_.dt;
      }
      return;
    case ActorPhase::kAct:
      host_.actor_act(index_, t, plan_.dt);
      finished_ = host_.actor_check(index_, t);
      phase_ = ActorPhase::kCheck;
      sigma_ = 0.0;
      return;
    case ActorPhase::kCheck:
      phase_ = finished_ ? ActorPhase::kSend : ActorPhase::kAct;
      sigma_ = finished_ ? 0.0 : plan_.dt;
      return;
    case ActorPhase::kSend:
      phase_ = ActorPhase::kEnd;
      host_.actor_end(index_, t, finished_ ? ActionOutcome::kDone : ActionOutcome::kInterrupted);
      sigma_ = kInfinity;
      return;
    case ActorPhase::kReady:
    case ActorPhase::kEnd:
      sigma_ = kInfinity;
      return;
  }
}

void Actor::output() {
  if (phase_ != ActorPhase::kSend) return;
  if (finished_) done.emit(Signal{index_});
  ended.emit(Signal{index_});
}

// ---------------------------------------------------------------- Timer

Timer::Timer(std::string name, Time at, Time now)
    : devs::Atomic(std::move(name)), fire(add_out_port<Signal>("fire")), sigma_(std::max(0.0, at - now)) {}

// ---------------------------------------------------------------- ScenarioGenerator

ScenarioGenerator::ScenarioGenerator(std::size_t n_actions, Generate generate)
    : devs::Atomic("scenario_generator"),
      start(add_in_port<Control>("start")),
      action(add_out_port<Signal>("action")),
      n_(n_actions),
      generate_(std::move(generate)) {}

void ScenarioGenerator::delta_ext(Time) {
  if (!generating_ && next_ < n_ && !start.empty()) generating_ = true;
}

void ScenarioGenerator::delta_int() {
  generate_(static_cast<ActionIndex>(next_));  // Action = GenerateAction()
  ++next_;
  generating_ = next_ < n_;                    // Finished = IsFinished()
}

void ScenarioGenerator::output() { action.emit(Signal{static_cast<std::int32_t>(next_)}); }

// ---------------------------------------------------------------- Executor

Executor::Executor()
    : devs::Atomic("executor"),
      control(add_in_port<Control>("control")),
      start(add_out_port<Signal>("start")),
      stop(add_out_port<Signal>("stop")),
      result(add_out_port<ResultMsg>("result")) {}

void Executor::delta_ext(Time) {
  for (Control c : control.values()) {
    switch (phase_) {
      case ExecutorPhase::kIdle:
        if (c == Control::kStart && !stopped_) phase_ = ExecutorPhase::kReady;
        break;
      case ExecutorPhase::kPlay:
        if (c == Control::kPause) phase_ = ExecutorPhase::kPausing;
        if (c == Control::kStop) phase_ = ExecutorPhase::kStopping;
        break;
      case ExecutorPhase::kPause:
        if (c == Control::kStart) phase_ = ExecutorPhase::kReady;
        if (c == Control::kStop) phase_ = ExecutorPhase::kStopping;
        break;
      case ExecutorPhase::kReady:
      case ExecutorPhase::kPausing:
        // A stop that arrives while a zero-time transition is due is not lost.
        if (c == Control::kStop) phase_ = ExecutorPhase::kStopping;
        break;
      case ExecutorPhase::kStopping:
        break;
    }
  }
}

void Executor::delta_int() {
  switch (phase_) {
    case ExecutorPhase::kReady: phase_ = ExecutorPhase::kPlay; break;
    case ExecutorPhase::kPausing: phase_ = ExecutorPhase::kPause; break;
    case ExecutorPhase::kStopping:
      phase_ = ExecutorPhase::kIdle;
      stopped_ = true;
      break;
    default: break;
  }
}

void Executor::output() {
  const Time t = next_time();
  switch (phase_) {
    case ExecutorPhase::kReady:
      start.emit(Signal{0});
      result.emit(ResultMsg{ResultMsg::Source::kExecutor, t, ExecutorPhase::kPlay});
      break;
    case ExecutorPhase::kPausing:
      stop.emit(Signal{0});
      result.emit(ResultMsg{ResultMsg::Source::kExecutor, t, ExecutorPhase::kPause});
      break;
    case ExecutorPhase::kStopping:
      stop.emit(Signal{0});
      result.emit(ResultMsg{ResultMsg::Source::kExecutor, t, ExecutorPhase::kIdle});
      break;
    default: break;
  }
}

Time Executor::ta() const {
  switch (phase_) {
    case ExecutorPhase::kReady:
    case ExecutorPhase::kPausing:
    case ExecutorPhase::kStopping: return 0.0;
    default: return kInfinity;
  }
}

// ---------------------------------------------------------------- Integrator

Integrator::Integrator(ScenarioHost& host, Time max_macro_step, std::function<Time()> horizon, std::size_t n_actions)
    : devs::Atomic("integrator"),
      trigger_on(add_in_port<Signal>("trigger_on")),
      trigger_off(add_in_port<Signal>("trigger_off")),
      result(add_out_port<ResultMsg>("result")),
      events(add_out_port<EventHit>("events")),
      host_(host),
      max_step_(max_macro_step),
      horizon_(std::move(horizon)) {
  for (std::size_t i = 0; i < n_actions; ++i) action_events_.push_back(&add_out_port<EventHit>("event_" + std::to_string(i)));
}

void Integrator::delta_ext(Time e) {
  // IDLE × Trigger → SOLVE, SOLVE × Trigger → IDLE (the Executor's start and stop).
  const Time t = last_time() + e;
  if (!trigger_off.empty()) {
    solving_ = false;
  } else if (!trigger_on.empty()) {
    solving_ = true;
  }
  // The plant may already be ahead (integrated up to the horizon): resume from there, with
  // the events located at that time still to be reported.
  sigma_ = std::max(0.0, reached_ - t);
}

void Integrator::delta_int() {
  // SOLVE → SOLVE: Result = Integrate(), up to the next event of any other model.
  const Time t = next_time();
  hits_.clear();
  const Time t_end = std::min(t + max_step_, horizon_());
  if (t_end > t) {
    AdvanceOutcome out = host_.advance(t_end);
    ++advances_;
    hits_ = std::move(out.hits);
    reached_ = out.reached;
    sigma_ = std::max(0.0, out.reached - t);
    host_.after_advance(out.reached);
  } else {
    sigma_ = 0.0;
  }
}

void Integrator::output() {
  result.emit(ResultMsg{ResultMsg::Source::kIntegrator, next_time(), ExecutorPhase::kPlay});
  for (const EventHit& h : hits_) {
    if (h.owner == EventHit::Owner::kActor) {
      action_events_[static_cast<std::size_t>(h.index)]->emit(h);
    } else {
      events.emit(h);
    }
  }
}

// ---------------------------------------------------------------- Guard

Guard::Guard(std::int32_t index, const GuardPlan& plan, ScenarioHost& host)
    : devs::Atomic("guard_" + plan.id),
      event(add_in_port<EventHit>("event")),
      arm(add_in_port<Signal>("arm")),
      fired(add_out_port<Signal>("fired")),
      index_(index),
      plan_(plan),
      host_(host) {}

void Guard::delta_ext(Time e) {
  const Time t = last_time() + e;
  // A relation of the condition crossed (either way), or the guard was armed: the whole
  // condition decides, not the relation alone (`a and (b or c)` is not true when b is).
  bool hit = !arm.empty();
  for (const EventHit& h : event.values()) hit = hit || (h.owner == EventHit::Owner::kGuard && h.index == index_);
  if (!hit) {
    sigma_ = holding_ ? sigma_ - e : kInfinity;
    return;
  }
  const bool holds = host_.guard_holds(index_, t);
  if (fired_) {  // re-armed only once the condition has been false
    if (!holds) fired_ = false;
    sigma_ = kInfinity;
    return;
  }
  if (holds && !holding_) {
    holding_ = true;
    sigma_ = plan_.hold;
  } else if (!holds && holding_) {
    holding_ = false;
    sigma_ = kInfinity;
  } else {
    sigma_ = holding_ ? sigma_ - e : kInfinity;
  }
}

void Guard::delta_int() {
  fired_ = true;
  holding_ = false;
  ++fire_count_;
  host_.guard_fired(index_, next_time());
  sigma_ = kInfinity;
}

// ---------------------------------------------------------------- Supervisor

Supervisor::Supervisor(const ScenarioPlan& plan, ScenarioHost& host)
    : devs::Atomic("supervisor"),
      ended(add_in_port<Signal>("ended")),
      done(add_in_port<Signal>("done")),
      guard_fired(add_in_port<Signal>("guard_fired")),
      event(add_in_port<EventHit>("event")),
      armed(add_in_port<Signal>("armed")),
      control(add_out_port<Control>("control")),
      plan_(plan),
      host_(host),
      outcome_(plan.actions.size(), ActionOutcome::kNotStarted),
      guard_fired_(plan.guards.size(), false) {}


void Supervisor::delta_ext(Time e) {
  const Time t = last_time() + e;
  if (reason_ != Reason::kNone) {
    sigma_ = kInfinity;
    return;
  }
  std::vector<std::int32_t> finished;
  for (const Signal& s : done.values()) finished.push_back(s.source);
  for (const Signal& s : ended.values()) {
    auto i = static_cast<std::size_t>(s.source);
    outcome_[i] = std::find(finished.begin(), finished.end(), s.source) != finished.end()
                      ? ActionOutcome::kDone
                      : ActionOutcome::kInterrupted;
  }
  for (const Signal& s : guard_fired.values()) guard_fired_[static_cast<std::size_t>(s.source)] = true;

  // A relation of the stop condition crossed: the whole condition decides.
  bool stop_hit = false;
  for (const EventHit& h : event.values()) stop_hit = stop_hit || h.owner == EventHit::Owner::kStop;
  bool stop = stop_hit && plan_.has_stop && host_.stop_holds(t);
  // The stop condition is a state condition (state events above) or depends on the
  // actions' ends (`all done`): evaluate it at the start and whenever an action ends.
  if (!stop && (!armed.empty() || !ended.empty()) && plan_.has_stop && host_.stop_holds(t)) stop = true;
  if (stop) {
    reason_ = Reason::kStopCondition;
    sigma_ = 0.0;
    return;
  }
  if (plan_.has_stop || (armed.empty() && ended.empty())) {
    sigma_ = kInfinity;
    return;
  }
  // Without a stop condition the scenario ends when every action has ended or can never start.
  // (the rule `all done` uses too: scenario/condition.hpp)
  if (all_done(plan_, outcome_)) {
    reason_ = Reason::kAllEnded;
    sigma_ = 0.0;
  } else {
    sigma_ = kInfinity;
  }
}

// ---------------------------------------------------------------- Sampler

Sampler::Sampler(ScenarioHost& host, Time interval) : devs::Atomic("sampler"), host_(host), interval_(interval) {}

void Sampler::delta_int() {
  host_.record(next_time());
  ++k_;
}

Time Sampler::ta() const {
  // Absolute sample times k·Δ, so that long runs do not drift.
  return std::max(0.0, static_cast<double>(k_) * interval_ - last_time());
}

// ---------------------------------------------------------------- Runner

const char* Runner::to_string(End e) {
  switch (e) {
    case End::kAllEnded: return "all actions ended";
    case End::kStopCondition: return "stop condition met";
    case End::kStopped: return "stopped";
    case End::kUntil: return "end time reached";
    case End::kPaused: return "paused";
    case End::kNoEvents: return "nothing left to simulate";
  }
  return "?";
}

Runner::Runner(const ScenarioPlan& plan, ScenarioHost& host) : plan_(plan) {
  auto horizon_target = std::make_shared<devs::Simulator*>(nullptr);
  model_ = make_overall_model(plan_, host, [horizon_target] { return (*horizon_target)->horizon(); });
  if (plan_.record_interval > 0.0) {
    // Before the Integrator in select order, so that its horizon includes every sample.
    auto& root = *model_.root;
    sampler_ = &root.emplace<Sampler>(host, plan_.record_interval);
    std::vector<std::string> order;
    for (const auto& c : root.components()) {
      if (c->name() != "integrator") order.push_back(c->name());
    }
    root.select(order);
  }
  sim_ = std::make_unique<devs::Simulator>(std::move(model_.root));
  *horizon_target = sim_.get();
}

Runner::~Runner() = default;

Time Runner::time() const { return sim_->time(); }

void Runner::control(Control c) {
  auto& ctrl = static_cast<devs::InPort<Control>&>(*model_.elements->simulation_ctrl);
  sim_->schedule_input(sim_->time(), ctrl, c);
}

void Runner::start() { control(Control::kStart); }
void Runner::pause() { control(Control::kPause); }
void Runner::stop() { control(Control::kStop); }

Runner::End Runner::run(Time until) {
  const Executor& ex = *model_.elements->executor;
  for (;;) {
    if (ex.stopped()) {
      switch (model_.elements->supervisor->reason()) {
        case Supervisor::Reason::kAllEnded: return End::kAllEnded;
        case Supervisor::Reason::kStopCondition: return End::kStopCondition;
        case Supervisor::Reason::kNone: return End::kStopped;
      }
    }
    const Time next = sim_->next_time();
    // Paused, with no control input left at this instant (a resume is one).
    if (ex.phase() == ExecutorPhase::kPause && next > sim_->time()) return End::kPaused;
    if (devs::is_passive(next)) return End::kNoEvents;
    if (next > until) {
      sim_->run_until(until);
      return End::kUntil;
    }
    sim_->step();
  }
}

// ---------------------------------------------------------------- overall model

OverallModel make_overall_model(const ScenarioPlan& plan, ScenarioHost& host, std::function<Time()> horizon) {
  auto elements = std::make_shared<ScenarioElements>();
  auto root = std::make_unique<devs::Coupled>("simulation");
  auto& ctrl = root->add_in_port<Control>("simulation_ctrl");
  auto& result = root->add_out_port<ResultMsg>("result");
  elements->simulation_ctrl = &ctrl;
  elements->root = root.get();
  elements->result = &result;
  elements->actors.assign(plan.actions.size(), nullptr);

  // select: Scenario Generator, Executor, Scenario, (Supervisor, Sampler), Integrator — the
  // Integrator last, so that it sees every other model's next event when it plans.
  ScenarioElements* el = elements.get();
  auto generate = [el, plan, &host](ActionIndex i) {
    devs::Coupled& sc = *el->scenario;
    const ActionPlan& ap = plan.actions[static_cast<std::size_t>(i)];
    auto& actor = sc.emplace<Actor>(i, ap, host);
    el->actors[static_cast<std::size_t>(i)] = &actor;
    const Time now = el->generator->next_time();
    for (std::size_t k = 0; k < actor.time_atoms().size(); ++k) {
      auto& timer = sc.emplace<Timer>(ap.id + "_at_" + std::to_string(k), actor.time_atoms()[k], now);
      sc.couple(timer.fire, *actor.time_trigger(k));
    }
    // Ends of earlier actions this one waits for, and later ones waiting for this one.
    for (std::size_t j = 0; j < el->actors.size(); ++j) {
      Actor* other = el->actors[j];
      if (other == nullptr) continue;
      if (auto* port = actor.action_trigger(static_cast<std::int32_t>(j))) sc.couple(other->done, *port);
      if (other != &actor) {
        if (auto* port = other->action_trigger(i)) sc.couple(actor.done, *port);
      }
    }
    for (std::size_t g = 0; g < el->guards.size(); ++g) {
      if (auto* port = actor.guard_trigger(static_cast<std::int32_t>(g))) sc.couple(el->guards[g]->fired, *port);
      const auto& ints = plan.guards[g].interrupts;
      if (std::find(ints.begin(), ints.end(), i) != ints.end()) sc.couple(el->guards[g]->fired, actor.interrupt);
    }
    // This actor's located events: Integrator.event_i → Scenario.event_i → actor.event.
    auto& in = sc.add_in_port<EventHit>("event_" + std::to_string(i));
    sc.couple(in, actor.event);
    el->root->couple(el->integrator->action_event(static_cast<std::size_t>(i)), in);
    sc.couple(actor.ended, static_cast<devs::OutPort<Signal>&>(sc.port("ended")));
    sc.couple(actor.done, static_cast<devs::OutPort<Signal>&>(sc.port("done")));
  };

  auto& generator = root->emplace<ScenarioGenerator>(plan.actions.size(), generate);
  auto& executor = root->emplace<Executor>();
  auto& scenario = root->emplace<devs::Coupled>("scenario");
  auto& sc_start = scenario.add_in_port<Signal>("start");
  auto& sc_events = scenario.add_in_port<EventHit>("events");
  auto& sc_ended = scenario.add_out_port<Signal>("ended");
  auto& sc_done = scenario.add_out_port<Signal>("done");
  auto& sc_guards = scenario.add_out_port<Signal>("guard_fired");
  auto& supervisor = root->emplace<Supervisor>(plan, host);
  auto& integrator = root->emplace<Integrator>(host, plan.max_macro_step, std::move(horizon), plan.actions.size());
  elements->generator = &generator;
  elements->executor = &executor;
  elements->scenario = &scenario;
  elements->supervisor = &supervisor;
  elements->integrator = &integrator;

  for (std::size_t g = 0; g < plan.guards.size(); ++g) {
    auto& guard = scenario.emplace<Guard>(static_cast<std::int32_t>(g), plan.guards[g], host);
    scenario.couple(sc_events, guard.event);
    scenario.couple(sc_start, guard.arm);
    scenario.couple(guard.fired, sc_guards);
    elements->guards.push_back(&guard);
  }

  // EIC
  root->couple(ctrl, executor.control);
  root->couple(ctrl, generator.start);
  // IC
  root->couple(executor.start, sc_start);
  root->couple(executor.start, integrator.trigger_on);
  root->couple(executor.stop, integrator.trigger_off);
  root->couple(integrator.events, sc_events);
  root->couple(sc_ended, supervisor.ended);
  root->couple(sc_done, supervisor.done);
  root->couple(sc_guards, supervisor.guard_fired);
  root->couple(integrator.events, supervisor.event);
  root->couple(executor.start, supervisor.armed);
  root->couple(supervisor.control, executor.control);
  // EOC
  root->couple(executor.result, result);
  root->couple(integrator.result, result);
  return OverallModel{std::move(root), std::move(elements)};
}

}  // namespace scn::scenario
