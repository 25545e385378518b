#pragma once
// Small builders for manifest entries, so a manifest reads as a table:
//   quantity("rate", dim::velocity).required().describe("pay-out rate")
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scn/plugin/manifest.hpp"

namespace scn::plugin {

class Spec {
 public:
  explicit Spec(std::string name, ValueKind kind) {
    s_.name = std::move(name);
    s_.kind = kind;
  }
  Spec& dimension(Dimension d) { s_.dimension = d; return *this; }
  Spec& per_coordinate() { s_.per_coordinate = true; return *this; }
  Spec& required() { s_.required = true; return *this; }
  Spec& default_value(double v) { s_.default_value = v; return *this; }
  Spec& min(double v) { s_.min = v; return *this; }
  Spec& max(double v) { s_.max = v; return *this; }
  Spec& choices(std::vector<std::string> c) { s_.choices = std::move(c); return *this; }
  Spec& describe(std::string d) { s_.description = std::move(d); return *this; }
  operator SettingSpec() const { return s_; }  // NOLINT(google-explicit-constructor)

 private:
  SettingSpec s_;
};

/// A scalar with a dimension (SI).
inline Spec quantity(std::string name, Dimension d) { return Spec(std::move(name), ValueKind::quantity).dimension(d); }
/// Three numbers sharing one dimension.
inline Spec vector3(std::string name, Dimension d) { return Spec(std::move(name), ValueKind::vector3).dimension(d); }
/// One of a list of words.
inline Spec symbol(std::string name, std::vector<std::string> choices) {
  return Spec(std::move(name), ValueKind::symbol).choices(std::move(choices));
}
/// A name in the model: a body point ("Body.point"), a body, a force-module instance.
inline Spec reference(std::string name) { return Spec(std::move(name), ValueKind::reference); }

inline ObservableSpec observable(std::string name, Dimension d, std::string description = {},
                                 bool per_coordinate = false) {
  return ObservableSpec{std::move(name), d, per_coordinate, std::move(description)};
}

}  // namespace scn::plugin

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
