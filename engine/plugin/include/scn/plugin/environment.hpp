#pragma once
// The shared environment force modules read: gravity, the sea (still-water level, depth,
// density, incident waves) and the air (density, wind). World axes, z up; the still-water
// level is the plane z = sea.level. Times are scenario times (s), SI throughout.
//
// The runtime builds one Environment per run from the scenario's `sea { … }` and `air { … }`
// blocks (defaults: no sea, still air of standard density) and hands it to every force module
// it creates. The wave and wind fields are engine services (engine/env): linear, seeded and
// deterministic, so the same scenario gives the same bytes. They are immutable once built
// and safe to read from several threads.
#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace scn::plugin {

using Point3 = std::array<double, 3>;

/// Incident wave field: a sum of linear (Airy) components over finite or infinite depth,
///   η(x, y, t) = Σ a_i cos(k_i (x cos β_i + y sin β_i) − ω_i t + φ_i),
/// with ω_i² = g k_i tanh(k_i h) solved exactly for k_i. Kinematics below the still-water
/// level from Airy theory; above it (z > level) the values at the still-water level
/// (constant stretching above the mean level) — documented where the field is built.
class WaveField {
 public:
  struct Component {
    double amplitude = 0;   ///< a (m)
    double omega = 0;       ///< ω (rad/s)
    double wavenumber = 0;  ///< k (rad/m), from the dispersion relation at the sea's depth
    double heading = 0;     ///< β (rad): direction the wave travels, from +x towards +y
    double phase = 0;       ///< φ (rad)
  };
  virtual ~WaveField() = default;
  /// The components, in a fixed order (for excitation from frequency-domain coefficients).
  [[nodiscard]] virtual const std::vector<Component>& components() const = 0;
  /// Free-surface elevation above the still-water level (m).
  [[nodiscard]] virtual double elevation(double x, double y, double t) const = 0;
  /// Water particle velocity (m/s) and acceleration (m/s²) at a point.
  [[nodiscard]] virtual Point3 velocity(const Point3& p, double t) const = 0;
  [[nodiscard]] virtual Point3 acceleration(const Point3& p, double t) const = 0;
  /// Dynamic pressure (Pa) at a point (ρ g a … Airy), 0 above the surface.
  [[nodiscard]] virtual double dynamic_pressure(const Point3& p, double t) const = 0;
  /// Elevations at n points (x[i], y[i]) at one time, into eta[i]: the same values as
  /// elevation(), within rounding. A field may override it with a faster batch evaluation
  /// (ABI 5).
  virtual void elevations(const double* x, const double* y, std::size_t n, double t, double* eta) const {
    for (std::size_t i = 0; i < n; ++i) eta[i] = elevation(x[i], y[i], t);
  }
};

/// Wind field: mean profile with height plus an optional gust, uniform over the horizontal
/// plane unless the field says otherwise.
class WindField {
 public:
  virtual ~WindField() = default;
  /// Wind velocity (m/s, world axes, horizontal) at a point and time.
  [[nodiscard]] virtual Point3 velocity(const Point3& p, double t) const = 0;
};

struct Sea {
  bool present = false;        ///< false: no water anywhere (hydro modules refuse to run)
  double level = 0.0;          ///< z of the still-water level (m)
  double density = 1025.0;     ///< ρ (kg/m³)
  double depth = std::numeric_limits<double>::infinity();  ///< h (m), still-water level to seabed
  std::shared_ptr<const WaveField> waves;  ///< null: calm sea
  [[nodiscard]] double seabed() const { return level - depth; }
};

struct Air {
  double density = 1.225;                  ///< ρ_air (kg/m³)
  std::shared_ptr<const WindField> wind;   ///< null: still air
};

struct Environment {
  double gravity = 9.80665;  ///< g (m/s²), along −z (the value the gravity module uses too)
  Sea sea;
  Air air;
};

}  // namespace scn::plugin
