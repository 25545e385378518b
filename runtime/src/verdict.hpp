#pragma once
// The verdict's step observer over the plant (internal to the runtime; the checks are listed
// in scn/runtime/verdict.hpp). observe(t) after every accepted step, with the World evaluated
// at t; O(hoists + wires + bodies + clearances) per call, no allocation, no stored series.
#include <cstdint>
#include <memory>
#include <vector>
#include <string>

#include "plant.hpp"
#include "scn/runtime/verdict.hpp"

namespace scn::scenario {
enum class ActorPhase : std::uint8_t;
}

namespace scn::runtime {

class VerdictObserver {
 public:
  /// Throws CompileError when a capacity or the lift names something not in the plant.
  VerdictObserver(const RunSpec& spec, const Plant& plant);
  ~VerdictObserver();
  VerdictObserver(const VerdictObserver&) = delete;
  VerdictObserver& operator=(const VerdictObserver&) = delete;

  /// The state at time t (the World evaluated there). An instant counts once the next
  /// observed one is not earlier, or when finish() is given an end time not before it.
  void observe(double t);
  /// The actors' phases, indexed as RunSpec::actions and kept current by the run loop: the
  /// lift's windows read them at every observed instant (without it no action is under way).
  void watch_actions(const std::vector<scenario::ActorPhase>* phases);
  /// A guard fired at t.
  void guard_fired(const std::string& guard, double t);
  /// The checks and warnings over the instants up to the run's end time.
  [[nodiscard]] Verdict finish(double end_time);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace scn::runtime
