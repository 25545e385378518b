#pragma once
// The runtime: compiles a checked .scn document into the engine's structures and runs it.
//
//   dsl::Document ──compile──▶ mbd::World (multibodies, wires, force modules from plug-ins,
//                               initial state)
//                 ──compile──▶ scenario::ScenarioPlan (actions, guards, stop) + WorldHost
//   Runner(overall DEVS model) over WorldHost ──▶ results folder
//
// The WorldHost implements the scenario's ScenarioHost over the World and its integrator:
// Act() and Check() go to the actor kinds' behaviours, every `until`, guard and stop
// condition is armed as state events so that it fires at the located crossing, and the
// recorder samples the plant at exact times.
//
// Results (all written under a temporary name, then renamed, also when a run fails):
//   timeseries.csv   time, joints, bodies, wires, actor phases at the record rate
//   timeseries.h5    the same as /timeseries (rows × columns), when large or asked for
//   events.jsonl     one JSON object per actor transition: {"t", "actor", "from", "to"}
//   summary.json     end reason, each action's start/end/outcome, wire maxima, statistics
//   timing.json      wall time and speed (the only file that differs between equal runs)

#include <atomic>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scn/dsl/ir.hpp"
#include "scn/mbd/world.hpp"
#include "scn/plugin/api.hpp"
#include "scn/scenario/models.hpp"

namespace scn::runtime {

/// A document that cannot be turned into a runnable model; the message names the element
/// and its source position.
class CompileError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run that failed numerically or in a plug-in; the message names the time, the element
/// involved and a likely cause.
class RunError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where actor behaviours and force elements come from (the plug-in registry).
struct Factories {
  std::function<std::unique_ptr<plugin::ActorBehaviour>(const std::string& kind, mbd::World&,
                                                        const plugin::Target&, const plugin::Settings&)>
      actor;
  std::function<std::unique_ptr<mbd::ForceElement>(const std::string& kind, const mbd::World&,
                                                   const std::string& instance, const plugin::Target&,
                                                   const plugin::Settings&, const plugin::Environment&)>
      force;
};

struct RunOptions {
  std::string output_dir;           // empty: write nothing
  double record_interval = 0.1;     // [s]
  double until = devs::kInfinity;   // end time [s]
  bool progress = false;            // one status line on stderr
  bool hdf5 = false;                // also write timeseries.h5 (always when large)
  std::size_t hdf5_threshold = 1'000'000;  // values in the time series above which HDF5 is written
  const std::atomic<bool>* interrupt = nullptr;  // set (e.g. by Ctrl-C) to stop cleanly
  const std::atomic<int>* interrupt_signal = nullptr;  // the signal that set it (end reason)
};

struct ActionResult {
  std::string id, title;
  double start = -1, end = -1;      // [s]; −1 when it did not happen
  scenario::ActionOutcome outcome = scenario::ActionOutcome::kNotStarted;
};

struct WireResult {
  std::string name;
  double max_tension = 0;           // total over the parts [N]
  double time_of_max = 0;           // [s]
};

struct RunResult {
  std::string end_reason;           // "all actions ended", "stop condition met", …
  bool ok = true;                   // false: numerical failure or plug-in error
  std::string error;                // the message when !ok
  double end_time = 0;
  std::vector<ActionResult> actions;
  std::vector<WireResult> wires;
  std::uint64_t integrator_steps = 0, rhs_evaluations = 0, devs_events = 0, devs_transitions = 0,
                samples = 0;
  double wall_seconds = 0;
};

class WorldHost;

class Simulation {
 public:
  /// Compiles the document (which must outlive the simulation); throws CompileError with
  /// positions taken from `sources` (may be null).
  Simulation(const dsl::Document& doc, const dsl::SourceSet* sources, const Factories& factories);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs to the end (or options.until); never throws for a failed run: the result says why.
  RunResult run(const RunOptions& options);
  /// Back to the initial state: the World, the actors' behaviours and the scenario are built
  /// again from the document, so the next run() replays the first exactly.
  void reset();

  [[nodiscard]] mbd::World& world();
  [[nodiscard]] const scenario::ScenarioPlan& plan() const;

 private:
  const dsl::Document& doc_;
  const dsl::SourceSet* sources_;
  Factories factories_;
  std::unique_ptr<WorldHost> host_;
};

/// Writes `text` to path atomically (temporary file, then rename).
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace scn::runtime
