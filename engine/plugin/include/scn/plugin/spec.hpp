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
