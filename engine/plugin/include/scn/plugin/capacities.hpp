#pragma once
// The lift plan's capacities and limits, declared here once: the language checks names,
// dimensions and ranges against these tables, and the runtime's verdict reads each value (or
// its default) through the same declaration, so lint and run cannot disagree.
//
//   wire  { SWL = 500 tf }                  hoist: dynamic hook load (total tension) ≤ SWL
//   wire  { MBL = 2.5 MN  safety_factor = 3 }  sling/grommet: tension ≤ MBL / safety factor
//   wire  { share = 0.6 }                   planned fraction of the load's weight on this hoist
//   body  { SWL = 500 tf }                  hook: Σ tension of the wires ending (`to`) on it ≤ SWL
//   lift  { class  DAF  load  rigging  tilt_limit  slack_fraction  share_tolerance
//           clearance A B { min }
//           window CHECK... { during = [A1, A2] | except = [A1, A2] } }
//
// Values are SI (N, kg, rad, m); fractions are dimensionless.
#include <string>
#include <vector>

#include "scn/plugin/spec.hpp"

namespace scn::plugin {

/// Capacities a wire may carry (hoist wires and slings / grommets).
inline const std::vector<SettingSpec>& wire_capacities() {
  static const std::vector<SettingSpec> t = {
      quantity("SWL", dim::force).min(0).describe("safe working load of the hoist: its total tension is checked against it"),
      quantity("MBL", dim::force).min(0).describe("minimum breaking load of the sling or grommet"),
      quantity("safety_factor", dim::none).min(1).default_value(1).describe("sling safety factor: tension ≤ MBL / safety_factor"),
      quantity("share", dim::none).min(0).max(1).describe("planned fraction of the load's weight this hoist carries"),
  };
  return t;
}

/// Capacities a body may carry (a hook block).
inline const std::vector<SettingSpec>& body_capacities() {
  static const std::vector<SettingSpec> t = {
      quantity("SWL", dim::force).min(0).describe("safe working load of the hook: the wires ending on it are checked against it"),
      quantity("share", dim::none).min(0).max(1).describe("planned fraction of the load's weight this hook carries"),
  };
  return t;
}

/// The lift's class and limits (`lift { ... }`, at most one per file).
inline const std::vector<SettingSpec>& lift_settings() {
  static const std::vector<SettingSpec> t = {
      symbol("class", {"onshore", "inshore", "offshore"}).describe("where the lift is made: picks the DAF table's column"),
      quantity("DAF", dim::none).min(1).describe("design dynamic amplification factor; absent: from the table by weight class"),
      reference("load").describe("the lifted body: its weight (with rigging) and its tilt"),
      quantity("rigging", dim::mass).min(0).default_value(0).describe("rigging mass added to the load's weight"),
      quantity("tilt_limit", dim::angle).min(0).describe("block tilt limit; default 2 deg with one hoist, 3 deg with two or more"),
      quantity("slack_fraction", dim::none).min(0).max(1).default_value(0.1).describe("a sling's minimum dynamic tension must stay above this fraction of its static tension"),
      quantity("share_tolerance", dim::none).min(0).max(1).default_value(0.05).describe("a hoist's share may exceed its planned share by this much"),
  };
  return t;
}

/// A clearance between two named bodies (`clearance A B { min = 1 m }` inside `lift`).
inline const std::vector<SettingSpec>& clearance_settings() {
  static const std::vector<SettingSpec> t = {
      quantity("min", dim::length).min(0).default_value(0).describe("the smallest distance allowed between the two shapes"),
  };
  return t;
}

/// A check a `window` can restrict, by the key a script writes, with the verdict's check
/// names it covers (scn/runtime/verdict.hpp).
struct LiftCheckKey {
  std::string key;
  std::vector<std::string> checks;
  std::string description;
};

/// The checks whose judging a `window` restricts (`window tilt share { except = [D1, D2] }`).
/// The static hook load × DAF is judged from the plan, not over the run: it has no window.
inline const std::vector<LiftCheckKey>& lift_check_keys() {
  static const std::vector<LiftCheckKey> t = {
      {"hook_load", {"dynamic hook load"}, "the hook load against SWL"},
      {"DAF", {"DAF"}, "the achieved DAF against the design DAF"},
      {"share", {"load share"}, "each hoist's share of the total hook load against its planned share"},
      {"tilt", {"block tilt"}, "the load's tilt against tilt_limit"},
      {"sling_load", {"sling load"}, "each sling's tension against MBL / safety_factor"},
      {"slack_sling", {"slack sling"}, "each sling's minimum tension against slack_fraction of its static tension"},
      {"clearance", {"clearance"}, "the distance between the shapes of two bodies against its min"},
      {"effort", {"joint effort", "winch line pull"}, "drive efforts against their capacities"},
  };
  return t;
}

/// When the checks a window names are judged (`window tilt { except = [D1, D2] }` inside
/// `lift`, one window per check). Each setting is a list of actions, `[A1, A2]` (or one
/// action, `A1`); an action is under way from the moment its trigger fires — its `interval`
/// included, so the pause before a phase belongs to that phase — until it ends (done or
/// interrupted). Give one of the two.
inline const std::vector<SettingSpec>& window_settings() {
  static const std::vector<SettingSpec> t = {
      reference("during").describe("the checks are judged only while one of these actions is under way"),
      reference("except").describe("the checks are judged except while one of these actions is under way"),
  };
  return t;
}

/// The lift classes of the DAF table.
enum class LiftClass { onshore, inshore, offshore };

/// The design DAF in air by gross weight (t) and class (DNV-ST-N001 / Noble Denton 0027/ND):
///   weight [t]      onshore  inshore  offshore
///   100 – 300        1.05     1.12     1.25
///   300 – 1000       1.05     1.10     1.20
///   1000 – 2500      1.03     1.08     1.15
///   over 2500        1.03     1.05     1.10
/// Below 100 t the table has no row here: the 100–300 t row is returned and `below_table`
/// set (give `DAF` in the lift to decide it).
inline double design_daf(LiftClass c, double weight_tonnes, bool* below_table = nullptr) {
  static const double rows[4][3] = {{1.05, 1.12, 1.25}, {1.05, 1.10, 1.20}, {1.03, 1.08, 1.15}, {1.03, 1.05, 1.10}};
  const int r = weight_tonnes <= 300 ? 0 : weight_tonnes <= 1000 ? 1 : weight_tonnes <= 2500 ? 2 : 3;
  if (below_table != nullptr) *below_table = weight_tonnes < 100;
  return rows[r][static_cast<int>(c)];
}

}  // namespace scn::plugin
