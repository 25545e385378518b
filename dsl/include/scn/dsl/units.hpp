#pragma once
// Unit table: every unit symbol maps to an SI factor and a dimension. Compound units are
// written without blanks: `deg/min`, `kg.m^2`, `N·s/m`, `m/s^2`.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scn/plugin/dimension.hpp"

namespace scn::dsl {

using plugin::Dimension;

struct Quantity {
  double si = 0.0;    // value in SI (rad for angles)
  Dimension dim{};
};

struct UnitParseError {
  std::string symbol;   // the unknown symbol
  std::size_t offset;   // within the unit text
  std::string reason;   // set when the symbols are known but the unit is not valid (an exponent)
};

// Dimension exponents are stored in 8 bits; the language keeps each within +-kMaxUnitExponent.
inline constexpr int kMaxUnitExponent = 127;

// a * b^n, or nothing when an exponent of the result leaves +-kMaxUnitExponent.
std::optional<Dimension> dimension_product(Dimension a, Dimension b, int n);

// The unit a user writes for a dimension: N/m for a stiffness, N.m for a torque, N.s/m, kg/m^3,
// rad/s; otherwise SI base symbols with the negative exponents after one '/'. The text always
// parses back (UnitTable::parse) to the same dimension with factor 1.
std::string unit_text(Dimension d);

class UnitTable {
 public:
  UnitTable();  // the built-in table (docs/language.md lists it)
  bool contains(const std::string& symbol) const { return units_.count(symbol) != 0; }
  void add(const std::string& symbol, Quantity value) { units_[symbol] = value; }
  // Parses a compound unit; on failure returns the unknown symbol.
  std::optional<Quantity> parse(const std::string& text, UnitParseError* error = nullptr) const;
  std::vector<std::string> symbols() const;

 private:
  std::map<std::string, Quantity> units_;
};

}  // namespace scn::dsl
