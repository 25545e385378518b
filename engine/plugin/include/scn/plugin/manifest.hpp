#pragma once
// Manifests: what an actor kind or a force module accepts and provides, as plain data. The
// language checker validates every use against them without loading any code; plug-ins will
// supply them through the plug-in host.
#include <optional>
#include <string>
#include <vector>

#include "scn/plugin/dimension.hpp"

namespace scn::plugin {

// What an actor or a force module acts on.
enum class TargetKind { none, joint, wire, body };

inline const char* to_string(TargetKind k) {
  switch (k) {
    case TargetKind::joint: return "joint";
    case TargetKind::wire: return "wire";
    case TargetKind::body: return "body";
    case TargetKind::none: break;
  }
  return "none";
}

enum class ValueKind {
  quantity,  // a number with a dimension (scalar)
  vector3,   // three numbers sharing one dimension
  symbol,    // one of `choices`
  reference  // a name in the model (a body point, a body)
};

struct SettingSpec {
  std::string name;
  ValueKind kind = ValueKind::quantity;
  // For quantities: the dimension. When `per_coordinate` is set the dimension is multiplied
  // by the target's coordinate dimension (angle for a revolute joint, length for a prismatic
  // joint or a wire), so one `rate` serves both.
  Dimension dimension{};
  bool per_coordinate = false;
  bool required = false;
  std::optional<double> default_value;  // SI
  std::optional<double> min;            // SI, inclusive
  std::optional<double> max;            // SI, inclusive
  std::vector<std::string> choices;     // for symbols
  std::string description;
};

struct ObservableSpec {
  std::string name;
  Dimension dimension{};
  bool per_coordinate = false;  // as for SettingSpec
  std::string description;
  // Read on a target several force modules act on: false sums their values (loads), true
  // gives 1 when any of them reports a non-zero value, else 0 (a body on any support).
  bool any = false;
};

struct ActorManifest {
  std::string name;
  TargetKind target = TargetKind::none;
  std::vector<SettingSpec> settings;
  // Groups of settings of which exactly one must be given (a wire actor's rate or line_speed).
  std::vector<std::vector<std::string>> one_of;
  // A setting that must not be zero when another is given (a joint actor's `rate` when it has
  // a `target` to reach). Lint and the kind's create() both read these (check_actor_settings).
  struct NonzeroWhen {
    std::string setting;
    std::string when_given;
    std::string why;  // completes "<setting> 0 …", e.g. "never reaches the target"
  };
  std::vector<NonzeroWhen> nonzero_when;
  // Observables the actor's target provides while the actor exists (angle, length, tension).
  std::vector<ObservableSpec> observables;
  // The observable moved at the rate given by `rate_setting` (kinematic dry-run estimate);
  // empty when the kind drives nothing (body forces, collectors).
  std::string driven_observable;
  std::string rate_setting;
  // Wire actors: a setting that gives n·rate instead of the rate (the line speed at the drum
  // of a wire reeved with n parts); exactly one of it and `rate_setting` is given.
  std::string line_rate_setting;
  // The target's capacity that bounds the rate the target is moved at (|rate|, or the line
  // rate / parts): "max_rate" on a joint or a wire; empty when none. Lint refuses a rate above
  // it, and the run reads the same rule (driven_rate in check.hpp).
  std::string rate_capacity;
  std::string description;
};

struct ForceModuleManifest {
  std::string name;
  TargetKind target = TargetKind::none;
  std::vector<SettingSpec> settings;
  std::vector<ObservableSpec> observables;
  std::string description;
};

}  // namespace scn::plugin
