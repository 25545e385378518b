#pragma once
// What the scenario's DEVS models need from the continuous side, and nothing more.
//
// The runtime implements ScenarioHost over the multibody World, its integrator and the actor
// kinds' plug-ins; tests implement it over a toy plant. The DEVS models (Actor, Integrator,
// Guard, …) call it at the transitions the paper specifies, so Act() and Check() of an actor
// kind run exactly where section 4.3.2 puts them.

#include <cstdint>
#include <string>
#include <vector>

#include "scn/devs/time.hpp"

namespace scn::scenario {

using devs::Time;

/// Index of an action in the action list (also the actor's id).
using ActionIndex = std::int32_t;

/// How an action ended, or that it did not start.
enum class ActionOutcome : std::uint8_t { kNotStarted, kRunning, kDone, kInterrupted };
const char* to_string(ActionOutcome o);

/// A located state event: which scenario element's condition crossed zero.
struct EventHit {
  enum class Owner : std::uint8_t { kActor, kGuard, kStop };
  Owner owner;
  std::int32_t index;  // action, guard (or 0 for the stop condition)
  bool rising;         // the condition became true (false: it became false again)
};

struct AdvanceOutcome {
  Time reached;                  // the plant's time afterwards (<= the requested time)
  std::vector<EventHit> hits;    // events located at `reached`
};

class ScenarioHost {
 public:
  virtual ~ScenarioHost() = default;

  // ---- actors (the paper's Act() and Check(), plus activation and release) ----
  /// WAIT → ACT: the action starts at t (arm its end condition, take over its target).
  virtual void actor_begin(ActionIndex a, Time t) = 0;
  /// ACT → CHECK: Act(), applying the action over the step that just ended (t − dt, t].
  virtual void actor_act(ActionIndex a, Time t, Time dt) = 0;
  /// ACT → CHECK: Check(), true when the end condition is met at t.
  virtual bool actor_check(ActionIndex a, Time t) = 0;
  /// SEND → END: the action ends at t, done or interrupted; release its target.
  virtual void actor_end(ActionIndex a, Time t, ActionOutcome outcome) = 0;

  // ---- guards and the stop condition ----
  /// Does guard g's condition hold at t? (also arms its state events on first call)
  virtual bool guard_holds(std::int32_t g, Time t) = 0;
  virtual void guard_fired(std::int32_t g, Time t) = 0;
  /// Does the scenario's stop condition hold at t (false when there is none)?
  virtual bool stop_holds(Time t) = 0;

  // ---- the Integrator ----
  /// Integrates the plant from its current time towards t_end, stopping at the first state
  /// event. Throws on numerical failure (the message names the time and the cause).
  virtual AdvanceOutcome advance(Time t_end) = 0;
  /// Called after every Integrator transition that moved the plant.
  virtual void after_advance(Time t) { (void)t; }
  /// A recording instant: the plant is exactly at t (the Integrator stops there).
  virtual void record(Time t) { (void)t; }
};

}  // namespace scn::scenario
