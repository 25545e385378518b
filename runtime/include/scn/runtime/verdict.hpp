#pragma once
// The lift-plan verdict: checks of the run against the capacities and limits the model
// declares (scn/plugin/capacities.hpp), and built-in warnings that need no declaration.
// Evaluated at every accepted integrator step from the plant's state (streaming: extrema and
// their times only); it reads what the run computes and never changes it.
//
// Checks (one per subject; value and limit SI, except tilt in deg):
//   static hook load × DAF   W·share·DAF ≤ SWL                      (W = g·(m_load + rigging))
//   dynamic hook load        max_t hook load ≤ SWL
//   DAF                      max_t hook load / (W·share) ≤ design DAF
//   load share               max_t hook_i / Σ hook ≤ share_i + share_tolerance   (≥ 2 hoists,
//                            while the load hangs: from lift-off to set-down)
//   block tilt               max_t acos(|z_body · z_world|) ≤ tilt_limit   (either way up)
//   sling load               max_t tension ≤ MBL / safety_factor
//   slack sling              min tension while the load hangs ≥ slack_fraction · static tension
//   clearance                min_t distance(shape A, shape B) ≥ min
// margin = (limit − value)/|limit| for upper limits, (value − limit)/|limit| for lower ones.
// A lift's `window` restricts when a check is judged (scn/plugin/capacities.hpp).
#include <string>
#include <vector>

namespace scn::runtime {

struct VerdictCheck {
  std::string name, subject;
  double value = 0, limit = 0;
  std::string unit;
  double margin = 0;
  double time_of_worst = 0;  ///< s
  std::string status;        ///< PASS, FAIL or WARN
  /// When the check was judged, from the lift's window ("except during D1, D2"); empty: always.
  std::string window;
};

struct VerdictWarning {
  std::string kind;     ///< slack, over_mbl, jump, energy_jump, guard, daf_table, slack_sling
  std::string subject;
  double time = 0;      ///< s
  std::string message;
};

struct Verdict {
  std::string status = "PASS";  ///< FAIL if a check failed, else WARN if one warned, else PASS
  std::vector<VerdictCheck> checks;
  std::vector<VerdictWarning> warnings;
  [[nodiscard]] bool failed() const { return status == "FAIL"; }
};

/// summary.json's `verdict` (docs/report.md): {status, checks: [...], warnings: [...]}.
std::string verdict_json(const Verdict& v);

}  // namespace scn::runtime
