#include "scn/dsl/units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <numbers>

namespace scn::dsl {

namespace d = plugin::dim;

UnitTable::UnitTable() {
  const double pi = std::numbers::pi;
  const double g0 = 9.80665;
  // Length
  add("m", {1, d::length});
  add("mm", {1e-3, d::length});
  add("cm", {1e-2, d::length});
  add("km", {1e3, d::length});
  // Time
  add("s", {1, d::time});
  add("ms", {1e-3, d::time});
  add("min", {60, d::time});
  add("h", {3600, d::time});
  // Angle (a base dimension of its own)
  add("rad", {1, d::angle});
  add("deg", {pi / 180, d::angle});
  // Mass
  add("kg", {1, d::mass});
  add("t", {1e3, d::mass});
  // Force
  add("N", {1, d::force});
  add("kN", {1e3, d::force});
  add("MN", {1e6, d::force});
  add("tf", {1e3 * g0, d::force});  // tonne-force
  // Others often needed
  add("Hz", {1, plugin::Dimension{0, 0, -1, 0}});
  add("Pa", {1, plugin::Dimension{-1, 1, -2, 0}});
  add("kPa", {1e3, plugin::Dimension{-1, 1, -2, 0}});
  add("MPa", {1e6, plugin::Dimension{-1, 1, -2, 0}});
  add("J", {1, plugin::Dimension{2, 1, -2, 0}});
  add("W", {1, plugin::Dimension{2, 1, -3, 0}});
  add("kW", {1e3, plugin::Dimension{2, 1, -3, 0}});
  add("g0", {g0, d::acceleration});  // standard gravity as a unit: 1 g0
}

namespace {

// "m^2.s" and "s^2" from exponents; negatives written as magnitudes (they follow a '/').
std::string symbols(const std::array<std::pair<const char*, int>, 4>& parts, bool negative) {
  std::string out;
  for (const auto& [sym, e] : parts) {
    if (negative ? e >= 0 : e <= 0) continue;
    const int n = negative ? -e : e;
    out += (out.empty() ? "" : ".") + std::string(sym) + (n == 1 ? "" : "^" + std::to_string(n));
  }
  return out;
}

}  // namespace

std::string unit_text(Dimension dim) {
  static const std::pair<Dimension, const char*> named[] = {
      {d::none, "1"},          {d::force, "N"},        {d::torque, "N.m"},     {d::stiffness, "N/m"},
      {d::damping, "N.s/m"},   {d::inertia, "kg.m^2"}, {d::density, "kg/m^3"}, {d::angular_velocity, "rad/s"},
      {d::velocity, "m/s"},    {d::acceleration, "m/s^2"}, {Dimension{-1, 1, -2, 0}, "Pa"},
      {Dimension{2, 1, -3, 0}, "W"}, {Dimension{0, 0, -1, 0}, "Hz"}};
  for (const auto& [k, text] : named)
    if (k == dim) return text;
  // A force times the rest when there is one (N.m.s/rad, N/m^2), else base symbols.
  std::string head;
  Dimension rest = dim;
  if (dim.mass == 1 && dim.time <= -1) {
    head = "N";
    rest = dim / d::force;
  }
  const std::array<std::pair<const char*, int>, 4> parts{
      {{"kg", rest.mass}, {"m", rest.length}, {"s", rest.time}, {"rad", rest.angle}}};
  std::string num = symbols(parts, false);
  if (!head.empty()) num = num.empty() ? head : head + "." + num;
  const std::string den = symbols(parts, true);
  if (den.empty()) return num;
  if (!num.empty()) return num + "/" + den;
  std::string out;  // only negative exponents: s^-1.m^-2
  for (const auto& [sym, e] : parts)
    if (e < 0) out += (out.empty() ? "" : ".") + std::string(sym) + "^" + std::to_string(e);
  return out;
}

std::optional<Dimension> dimension_product(Dimension a, Dimension b, int n) {
  bool ok = true;
  const auto exp = [&](std::int8_t x, std::int8_t y) {
    const long r = x + static_cast<long>(y) * n;
    ok = ok && r >= -kMaxUnitExponent && r <= kMaxUnitExponent;
    return static_cast<std::int8_t>(ok ? r : 0);
  };
  const Dimension out{exp(a.length, b.length), exp(a.mass, b.mass), exp(a.time, b.time), exp(a.angle, b.angle)};
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Quantity> UnitTable::parse(const std::string& text, UnitParseError* error) const {
  // factor {('/' | '.' | '·') factor}, factor = symbol ['^' ['-'] digits]
  Quantity q{1.0, {}};
  std::size_t i = 0;
  int sign = 1;
  while (i <= text.size()) {
    const std::size_t start = i;
    while (i < text.size() && (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '_')) ++i;
    const std::string sym = text.substr(start, i - start);
    int exponent = 1;
    if (i < text.size() && text[i] == '^') {
      ++i;
      int e_sign = 1;
      if (i < text.size() && text[i] == '-') {
        e_sign = -1;
        ++i;
      }
      const std::size_t digits = i;
      int e = 0;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
        e = std::min(e * 10 + (text[i++] - '0'), 100000);  // saturates: never overflows an int
      exponent = e_sign * e;
      if (e > kMaxUnitExponent) {
        if (error)
          *error = {sym, digits,
                    "unit exponent out of range: " + text.substr(start, i - start) + " (at most " +
                        std::to_string(kMaxUnitExponent) + " in magnitude)"};
        return std::nullopt;
      }
    }
    const auto it = units_.find(sym);
    if (it == units_.end()) {
      if (error) *error = {sym, start, {}};
      return std::nullopt;
    }
    const int n = sign * exponent;
    q.si *= std::pow(it->second.si, n);
    const auto dim = dimension_product(q.dim, it->second.dim, n);
    if (!dim) {
      if (error)
        *error = {sym, start,
                  "unit exponent out of range: " + text + " (a dimension's exponent must stay within +-" +
                      std::to_string(kMaxUnitExponent) + ")"};
      return std::nullopt;
    }
    q.dim = *dim;
    if (i >= text.size()) break;
    if (text[i] == '/') {
      sign = -1;  // everything after '/' is in the denominator: N.s/m, m/s^2
      ++i;
    } else if (text[i] == '.') {
      ++i;
    } else if (text.compare(i, 2, "\xC2\xB7") == 0) {
      i += 2;
    } else {
      if (error) *error = {text.substr(i), i, {}};
      return std::nullopt;
    }
  }
  return q;
}

std::vector<std::string> UnitTable::symbols() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : units_) out.push_back(k);
  return out;
}

}  // namespace scn::dsl
