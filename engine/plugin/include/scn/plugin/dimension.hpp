#pragma once
// Physical dimension as a small exponent vector. Angle is its own base dimension so that a
// joint rate written in m/min is told apart from one in deg/min (rad would otherwise be 1).
#include <array>
#include <cstdint>
#include <string>

namespace scn::plugin {

struct Dimension {
  // Exponents of length [m], mass [kg], time [s], angle [rad].
  std::int8_t length = 0;
  std::int8_t mass = 0;
  std::int8_t time = 0;
  std::int8_t angle = 0;

  friend constexpr bool operator==(const Dimension&, const Dimension&) = default;

  constexpr Dimension operator*(const Dimension& o) const {
    return {static_cast<std::int8_t>(length + o.length), static_cast<std::int8_t>(mass + o.mass),
            static_cast<std::int8_t>(time + o.time), static_cast<std::int8_t>(angle + o.angle)};
  }
  constexpr Dimension operator/(const Dimension& o) const {
    return {static_cast<std::int8_t>(length - o.length), static_cast<std::int8_t>(mass - o.mass),
            static_cast<std::int8_t>(time - o.time), static_cast<std::int8_t>(angle - o.angle)};
  }
  constexpr Dimension pow(int n) const {
    return {static_cast<std::int8_t>(length * n), static_cast<std::int8_t>(mass * n),
            static_cast<std::int8_t>(time * n), static_cast<std::int8_t>(angle * n)};
  }
  constexpr bool dimensionless() const { return *this == Dimension{}; }

  // "m.kg.s^-2" style; "1" when dimensionless.
  std::string str() const {
    std::string out;
    const std::array<std::pair<const char*, int>, 4> parts{
        {{"m", length}, {"kg", mass}, {"s", time}, {"rad", angle}}};
    for (const auto& [sym, e] : parts) {
      if (e == 0) continue;
      if (!out.empty()) out += '.';
      out += sym;
      if (e != 1) out += '^' + std::to_string(e);
    }
    return out.empty() ? std::string("1") : out;
  }
};

// Named dimensions used by manifests and the unit table.
namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension length{1, 0, 0, 0};
inline constexpr Dimension mass{0, 1, 0, 0};
inline constexpr Dimension time{0, 0, 1, 0};
inline constexpr Dimension angle{0, 0, 0, 1};
inline constexpr Dimension velocity{1, 0, -1, 0};
inline constexpr Dimension acceleration{1, 0, -2, 0};
inline constexpr Dimension angular_velocity{0, 0, -1, 1};
inline constexpr Dimension force{1, 1, -2, 0};
inline constexpr Dimension torque{2, 1, -2, 0};
inline constexpr Dimension stiffness{0, 1, -2, 0};          // N/m
inline constexpr Dimension damping{0, 1, -1, 0};            // N.s/m
inline constexpr Dimension inertia{2, 1, 0, 0};             // kg.m^2
inline constexpr Dimension density{-3, 1, 0, 0};            // kg/m^3
}  // namespace dim

}  // namespace scn::plugin
