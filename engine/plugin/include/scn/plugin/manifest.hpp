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
};

struct ActorManifest {
  std::string name;
  TargetKind target = TargetKind::none;
  std::vector<SettingSpec> settings;
  // Observables the actor's target provides while the actor exists (angle, length, tension).
  std::vector<ObservableSpec> observables;
  // The observable moved at the rate given by `rate_setting` (kinematic dry-run estimate);
  // empty when the kind drives nothing (body forces, collectors).
  std::string driven_observable;
  std::string rate_setting;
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
