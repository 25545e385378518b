#pragma once
// Wind over the sea: the mean profile with height, the averaging-time gust reduction, and the
// dynamic (gust) wind of the NPD (Frøya) spectrum, after ISO 19901-1 / DNV-RP-C205 §2.3.
// Heights z are above the still-water level (m), speeds in m/s, times in s, frequencies in Hz.
//
// Mean wind, U0 the 1-hour mean speed at 10 m:
//   NPD      U(z, T) = U0 (1 + C ln(z/10)) (1 − 0.41 Iu(z) ln(T/T0)),   T0 = 3600 s, T ≤ T0
//            C = 5.73e-2 √(1 + 0.148 U0),  Iu(z) = 0.06 (1 + 0.043 U0) (z/10)^−0.22
//   power    U(z) = U0 (z/10)^α
// Heights below kMinHeight are taken at kMinHeight (the profiles are not defined at the sea).
//
// Gust: the longitudinal fluctuation u(z, t) about the 1-hour mean, a sum of N harmonics
//   u(z, t) = Σ_i √(2 S(f_i, z) Δf_i) cos(2π f_i t + φ_i)
// over logarithmic frequency bins between kGustMinFrequency and kGustMaxFrequency (the range
// of the spectrum), f_i drawn inside bin i and φ_i uniform in [0, 2π), both from the seed
// (std::mt19937_64, so the same seed gives the same wind everywhere). The NPD spectrum:
//   S(f, z) = 320 (U0/10)² (z/10)^0.45 / (1 + f̃^n)^(5/(3n)),
//   f̃ = 172 f (z/10)^(2/3) (U0/10)^−0.75,  n = 0.468            (m²/s² per Hz)
// The gust is fully coherent: every point sees the same phases, its amplitude following the
// spectrum at the point's own height; it blows along the mean direction (no lateral or
// vertical gust). A force module applies it at one point per body (the wind module: the
// centre of the body's projected area), i.e. uniformly over the body.
#include <memory>
#include <vector>

#include "scn/env/spec.hpp"
#include "scn/plugin/environment.hpp"

namespace scn::env {

inline constexpr double kMinHeight = 1.0;             ///< m
inline constexpr double kGustMinFrequency = 1.0 / 600.0;  ///< Hz
inline constexpr double kGustMaxFrequency = 0.5;          ///< Hz

/// C = 5.73e-2 √(1 + 0.148 U0).
double npd_profile_coefficient(double U0);
/// Iu(z) = 0.06 (1 + 0.043 U0) (z/10)^−0.22.
double npd_turbulence_intensity(double U0, double z);
/// NPD mean speed at height z for averaging time T (s).
double npd_mean_speed(double U0, double z, double averaging_time = 3600.0);
/// U0 (z/10)^α.
double power_law_speed(double U0, double z, double exponent);
/// NPD (Frøya) spectral density S(f, z) (m²/s² per Hz).
double npd_spectrum(double f, double U0, double z);

/// The wind of a WindSpec: mean profile along the heading, plus the NPD gust when asked.
/// Immutable; safe to read from several threads.
class ProfileWindField final : public plugin::WindField {
 public:
  /// `level`: z of the still-water level (heights are measured from it). Throws
  /// std::invalid_argument naming the value for an invalid spec.
  ProfileWindField(const WindSpec& spec, double level);
  [[nodiscard]] plugin::Point3 velocity(const plugin::Point3& p, double t) const override;
  /// Speed along the heading at height z above the still-water level and time t (m/s).
  [[nodiscard]] double speed(double z, double t) const;
  /// Mean part alone (the profile, with the averaging-time reduction when there is no gust).
  [[nodiscard]] double mean_speed(double z) const;
  /// Gust u(z, t) alone (0 without a gust).
  [[nodiscard]] double gust(double z, double t) const;
  struct Harmonic {
    double frequency = 0;  ///< f_i (Hz)
    double width = 0;      ///< Δf_i (Hz)
    double phase = 0;      ///< φ_i (rad)
  };
  [[nodiscard]] const std::vector<Harmonic>& harmonics() const { return harmonics_; }
  [[nodiscard]] const WindSpec& spec() const { return spec_; }

 private:
  WindSpec spec_;
  double level_;
  double cos_h_, sin_h_;
  std::vector<Harmonic> harmonics_;
  std::vector<double> ftilde_n_;  // (172 f_i (U0/10)^−0.75)^n, the height factor applied per call
  std::vector<double> omega_;     // 2π f_i
};

/// Checks a WindSpec (throws std::invalid_argument naming the value and what is allowed).
void validate(const WindSpec& spec);
/// The wind field of a spec; null for Profile::none or zero speed without gust (still air).
std::shared_ptr<const plugin::WindField> make_wind_field(const WindSpec& spec, double level = 0.0);

}  // namespace scn::env
