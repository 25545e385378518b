#pragma once
// The Parallel DEVS simulator: a flattened coordinator over the atomic models of a coupled
// model hierarchy.
//
// One step at time t (the smallest next-event time, or an input scheduled from outside):
//   collect imminents            (scheduler)            => atomics with t_next == t
//   λ of each imminent           (model output)         => output bags
//   route                        (precomputed tables)   => input bags, influencees
//   δint / δext / δconf          (in select order)      => new states, t_last = t
//   reschedule                   (ta)                   => t_next = t + ta
//   empty bags, apply structure changes made during the step
// Routing follows flat per-port tables computed from the coupling hierarchy (rebuilt lazily
// after a structure change), so a message costs no lookup. The scheduler is an indexed
// 4-ary heap ordered by (t_next, select order) plus a list of models due again at the
// current time, so one event costs O(log n) and only imminents and influencees are touched.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scn/devs/coupled.hpp"
#include "scn/devs/model.hpp"
#include "scn/devs/time.hpp"

namespace scn::devs {

/// What the trace hook is told: one transition of one model, or the outputs of one port.
struct TraceRecord {
  enum class Kind : std::uint8_t { kOutput, kInternal, kExternal, kConfluent };
  Time time;
  const Atomic* model;
  Kind kind;
  const PortBase* port;  // kOutput only: the port whose bag holds the outputs
};

struct RunStatistics {
  std::uint64_t steps = 0;
  TransitionCounts transitions;
  /// Values delivered to atomic input ports (each destination counts).
  std::uint64_t events = 0;
  std::uint64_t structure_changes = 0;
};

class Simulator {
 public:
  using TraceHook = std::function<void(const TraceRecord&)>;
  /// Called with each output port of the root model whose bag is non-empty after a step.
  using OutputListener = std::function<void(Time, const PortBase&)>;

  /// Takes the root model; every atomic gets t_last = start, t_next = start + ta().
  explicit Simulator(std::unique_ptr<Coupled> root, Time start = 0.0);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  [[nodiscard]] Coupled& root() noexcept { return *root_; }
  /// Time of the last step (or the start time).
  [[nodiscard]] Time time() const noexcept { return t_now_; }
  /// Time of the next step, kInfinity when everything is passive and no input is scheduled.
  [[nodiscard]] Time next_time();

  /// The earliest time at which a model other than those still to transition in the current
  /// step can change state: the next scheduled event or input, or time() while structure
  /// changes are pending. Called from the transition of the model last in select order, it
  /// is the next event time of all the others (the Integrator uses it to integrate exactly
  /// up to the next discrete event).
  [[nodiscard]] Time horizon() const noexcept;

  /// Executes one step; false (and nothing happens) when next_time() is +inf.
  bool step();
  /// Steps while next_time() <= t_end; afterwards time() is t_end unless nothing is left.
  void run_until(Time t_end);
  /// Steps until all models are passive, or `max_steps` steps were made.
  void run(std::uint64_t max_steps = UINT64_MAX);

  /// Schedules a value on an input port of the root model at time t >= time().
  template <class T>
  void schedule_input(Time t, InPort<T>& root_port, T value) {
    schedule_input_fn(t, root_port, [&root_port, v = std::move(value)] { root_port.push(v); });
  }

  void set_trace(TraceHook hook) { trace_ = std::move(hook); }
  void set_output_listener(OutputListener l) { output_listener_ = std::move(l); }

  [[nodiscard]] const RunStatistics& statistics() const noexcept { return stats_; }
  [[nodiscard]] std::size_t atomic_count();
  /// True while transitions of a step are executing (structure changes are then deferred).
  [[nodiscard]] bool in_step() const noexcept { return in_step_; }

 private:
  friend class Coupled;
  struct PendingOp;
  struct ScheduledInput;
  class Scheduler;

  void schedule_input_fn(Time t, PortBase& root_port, std::function<void()> push);
  void attach(Model& m);
  void detach(Model& m) noexcept;
  void defer(PendingOp op);
  void structure_changed() noexcept;
  void ensure_structure();
  void rebuild_order();
  void compute_routes(PortBase& p);
  void reschedule(Atomic& a, Time t);
  void check_ta(const Atomic& a, Time ta) const;
  void retire(std::unique_ptr<Model> m);

  std::unique_ptr<Coupled> root_;
  std::unique_ptr<Scheduler> sched_;
  Time t_now_;
  bool in_step_ = false;
  bool dirty_ = true;
  unsigned long long epoch_ = 1;

  std::vector<Atomic*> atoms_;         // in select order; atoms_[i]->index_ == i
  std::vector<Atomic*> now_;           // due again at t_now_ (ta == 0)
  std::vector<Atomic*> imminent_;
  std::vector<Atomic*> influenced_;
  std::vector<Atomic*> active_;        // imminents ∪ influencees, in select order
  std::vector<PortBase*> emitted_;     // output ports with values this step
  std::vector<PortBase*> filled_;      // input ports that received values this step
  std::vector<PortBase*> route_stack_; // scratch for compute_routes
  std::vector<Atomic*> added_;         // attached during the run, not yet initialised
  std::vector<PendingOp> pending_;
  std::vector<std::unique_ptr<Model>> retired_;
  std::vector<ScheduledInput> inputs_; // heap on time, then insertion order
  std::uint64_t input_seq_ = 0;

  TraceHook trace_;
  OutputListener output_listener_;
  RunStatistics stats_;
};

}  // namespace scn::devs
