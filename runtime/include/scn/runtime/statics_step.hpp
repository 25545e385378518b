#pragma once
// The statics step of a run: the static equilibrium of everything free before the dynamics
// start (solve::solve_statics), with the joints an action drives held at their initial
// positions, and its report for summary.json and `scn statics`.
//
//   (World, x0 = init positions as the guess, held joints) ──▶ x0 at equilibrium, v = 0
//                                                          ──▶ StaticsReport
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scn/mbd/world.hpp"
#include "scn/solve/statics.hpp"

namespace scn::runtime {

/// A contact force module's total normal force at the equilibrium (N): its `contact_force`.
struct ContactLoad {
  std::string name;
  double load = 0;
};

struct StaticsReport {
  bool solved = false;            ///< false: skipped (`init { statics = off }`)
  solve::StaticsResult result;
  std::vector<ContactLoad> contacts;
  /// Solved in still water: the scenario's waves left out of the equilibrium (see
  /// docs/language.md, init: Statics).
  bool still_water = false;
};

/// Statics that did not balance: the message says what and where; the report has the rest.
class StaticsError final : public std::runtime_error {
 public:
  StaticsError(const std::string& message, StaticsReport report)
      : std::runtime_error(message), report_(std::move(report)) {}
  const StaticsReport& report() const { return report_; }

 private:
  StaticsReport report_;
};

/// Solves the statics from x0 = [q; v] (q the guess) and writes the equilibrium positions into
/// x0 (the velocities stay as given; the equilibrium itself is at v = 0).
/// held_joints: (multibody, joint) pairs kept at x0's positions. gravity: |g| (m/s²), the
/// weight scale of the tolerances. Throws StaticsError (x0 unchanged) when it does not balance.
StaticsReport solve_initial_statics(mbd::World& world, mbd::VecX& x0,
                                    const std::vector<std::pair<int, int>>& held_joints, double gravity);

/// {"converged", "residual", "residual_at", "iterations", "method", "seconds",
///  "unconstrained": [...], "wires": [{"name", "tension"}], "contacts": [{"name", "load"}]}
/// as JSON text (one object, no trailing newline); {"skipped": true} when not solved.
/// with_time = false leaves out "seconds" (summary.json is the same bytes for the same input;
/// the wall time goes to timing.json as "statics_seconds").
std::string statics_json(const StaticsReport& report, int indent = -1, bool with_time = true);

/// Lines for a terminal: method, residual, each wire's tension and each contact's load.
std::string statics_text(const StaticsReport& report);

}  // namespace scn::runtime
