#pragma once
// Checking a use's settings against its manifest (for plug-ins creating their objects).
#include <cmath>
#include <string_view>

#include "scn/plugin/api.hpp"

namespace scn::plugin {

/// Checks settings against a manifest's specs: required ones given, numbers inside their
/// ranges, symbols among their choices. Throws SettingError naming `who` and the setting.
inline void check_settings(std::string_view who, const std::vector<SettingSpec>& specs, const Settings& s) {
  for (const SettingSpec& spec : specs) {
    if (!s.has(spec.name)) {
      if (spec.required)
        throw SettingError(std::string(who) + ": setting '" + spec.name + "' is required");
      continue;
    }
    const Settings::Value& v = s.get(spec.name);
    if (spec.kind == ValueKind::quantity) {
      if (!std::isfinite(v.number))
        throw SettingError(std::string(who) + ": setting '" + spec.name + "' is not a finite number");
      if (spec.min && v.number < *spec.min)
        throw SettingError(std::string(who) + ": setting '" + spec.name + "' = " + std::to_string(v.number) +
                           " is below its minimum " + std::to_string(*spec.min) + " (SI)");
      if (spec.max && v.number > *spec.max)
        throw SettingError(std::string(who) + ": setting '" + spec.name + "' = " + std::to_string(v.number) +
                           " is above its maximum " + std::to_string(*spec.max) + " (SI)");
    }
    if (spec.kind == ValueKind::symbol && !spec.choices.empty()) {
      bool ok = false;
      for (const auto& c : spec.choices) ok = ok || c == v.text;
      if (!ok) {
        std::string list;
        for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
        throw SettingError(std::string(who) + ": setting '" + spec.name + "' is '" + v.text + "', expected one of " +
                           list);
      }
    }
  }
}

/// A quantity setting, or the default its spec declares (or `fallback` when it has none).
inline double number_or_default(const std::vector<SettingSpec>& specs, const Settings& s, std::string_view name,
                                double fallback = 0.0) {
  if (s.has(name)) return s.number(name);
  for (const auto& spec : specs)
    if (spec.name == name && spec.default_value) return *spec.default_value;
  return fallback;
}

}  // namespace scn::plugin
