#pragma once
// Linear (Airy) incident waves over finite or infinite depth: the engine's wave field.
//
// Each component i has amplitude a_i (m), circular frequency ω_i (rad/s), wavenumber k_i
// (rad/m) from the dispersion relation ω² = g k tanh(k h), heading β_i (rad, direction of
// travel from +x towards +y) and phase φ_i (rad). With θ_i = k_i (x cos β_i + y sin β_i) − ω_i t + φ_i
// and ζ = z − level (≤ 0 below the still-water level), depth h:
//   η        = Σ a_i cos θ_i                                           (m)
//   u_horiz  = Σ a_i ω_i  cosh(k(ζ+h))/sinh(kh) cos θ_i  (along β_i)   (m/s)
//   w        = Σ a_i ω_i  sinh(k(ζ+h))/sinh(kh) sin θ_i                (m/s)
//   ∂u/∂t    = Σ a_i ω_i² cosh(k(ζ+h))/sinh(kh) sin θ_i  (along β_i)   (m/s²)
//   ∂w/∂t    = −Σ a_i ω_i² sinh(k(ζ+h))/sinh(kh) cos θ_i               (m/s²)
//   p_dyn    = Σ ρ g a_i cosh(k(ζ+h))/cosh(kh) cos θ_i                 (Pa)
// (deep water: every depth ratio becomes e^{kζ}). Above the still-water level the values at
// ζ = 0 are used (constant stretching) up to the local surface η; above η velocity,
// acceleration and dynamic pressure are zero. Below the seabed the values at the seabed.
//
// Irregular seas (JONSWAP, Pierson–Moskowitz) are long-crested sums of `components`
// components over ω ∈ [0.5 ω_p, 5 ω_p] in equal bins Δω; each component's frequency is
// drawn uniformly inside its bin, so no two are commensurate and the record does not repeat
// (an equally spaced comb would repeat after 2π/Δω, e.g. 8.5 min for 200 components at
// Tp = 8 s). Amplitudes a_i = √(2 S(ω_i) Δω), then scaled together so that the discrete
// spectrum carries exactly m0 = Σ a_i²/2 = Hs²/16. Random numbers come from the field's own
// std::mt19937_64 seeded with the spec's seed; for i = 0 … N−1 in order, two draws: first the
// frequency position u_i in the bin, then the phase φ_i = 2π v_i (each draw: the generator's
// top 53 bits / 2^53, so the same seed gives the same bytes on every platform).
#include <cstdint>
#include <vector>

#include "scn/plugin/environment.hpp"

namespace scn::env {

/// k (rad/m) with ω² = g k tanh(k h), ω > 0 (rad/s), h > 0 (m, may be +∞), g (m/s²).
/// Newton's method from Eckart's approximation, to a relative step of 1e-12.
double wavenumber(double omega, double depth, double gravity);

/// JONSWAP spectral density S(ω) (m²·s/rad) after DNV-RP-C205 3.5.5:
///   S(ω) = A_γ (5/16) Hs² ω_p⁴ ω⁻⁵ exp(−5/4 (ω/ω_p)⁻⁴) γ^exp(−(ω−ω_p)²/(2 σ² ω_p²)),
/// A_γ = 1 − 0.287 ln γ, σ = 0.07 (ω ≤ ω_p) or 0.09, ω_p = 2π/Tp; γ = 1 gives Pierson–Moskowitz.
double jonswap_density(double omega, double hs, double tp, double gamma);

/// Components of a regular wave of height H (m), period T (s).
std::vector<plugin::WaveField::Component> regular_components(double height, double period, double heading,
                                                             double phase, double depth, double gravity);

/// Components of a long-crested JONSWAP sea (gamma = 1: Pierson–Moskowitz), as described above.
std::vector<plugin::WaveField::Component> jonswap_components(double hs, double tp, double gamma, double heading,
                                                             std::uint64_t seed, int components, double depth,
                                                             double gravity);

/// cos x for any finite x, branch-free so that loops over it vectorise: x reduced to
/// r ∈ [−π, π] by a two-part 2π (Cody–Waite), cos r = 1 − 2 sin²(r/2) with the Taylor series
/// of sin to the 21st power on |r/2| ≤ π/2 (remainder below 3e-16). Absolute error ≲ 1e-15
/// for |x| < 1e6.
inline double fast_cos(double x) {
  constexpr double inv_two_pi = 0.15915494309189533577;
  constexpr double p1 = 6.28125;                    // 201/32: n·p1 exact for |n| < 2^44
  constexpr double p2 = 1.9353071795864769253e-3;   // 2π − p1
  const double n = __builtin_nearbyint(x * inv_two_pi);
  const double h = 0.5 * ((x - n * p1) - n * p2);
  const double h2 = h * h;
  // sin h = h Σ (−1)^k h^{2k}/(2k+1)!, k = 0 … 10 (Horner).
  double s = 1.0 / 51090942171709440000.0;
  s = s * h2 - 1.0 / 121645100408832000.0;
  s = s * h2 + 1.0 / 355687428096000.0;
  s = s * h2 - 1.0 / 1307674368000.0;
  s = s * h2 + 1.0 / 6227020800.0;
  s = s * h2 - 1.0 / 39916800.0;
  s = s * h2 + 1.0 / 362880.0;
  s = s * h2 - 1.0 / 5040.0;
  s = s * h2 + 1.0 / 120.0;
  s = s * h2 - 1.0 / 6.0;
  s = (s * h2 + 1.0) * h;
  return 1.0 - 2.0 * s * s;
}

/// The wave field: a fixed list of Airy components over a sea of given level, depth, density.
/// Immutable; safe to read from several threads.
class AiryWaveField final : public plugin::WaveField {
 public:
  AiryWaveField(std::vector<Component> components, double level, double depth, double density, double gravity);

  [[nodiscard]] const std::vector<Component>& components() const override { return components_; }
  [[nodiscard]] double elevation(double x, double y, double t) const override;
  /// Batch elevations: the components' phases in one vectorisable loop per point with a
  /// polynomial cosine (fast_cos, absolute error below 1e-15), equal to elevation() within 1e-13 Σ|a_i|.
  void elevations(const double* x, const double* y, std::size_t n, double t, double* eta) const override;
  [[nodiscard]] plugin::Point3 velocity(const plugin::Point3& p, double t) const override;
  [[nodiscard]] plugin::Point3 acceleration(const plugin::Point3& p, double t) const override;
  [[nodiscard]] double dynamic_pressure(const plugin::Point3& p, double t) const override;
  /// Σ |a_i| (m): no elevation exceeds it.
  [[nodiscard]] double max_elevation() const { return amplitude_sum_; }

 private:
  struct Depth {  // depth ratios of one component at ζ
    double ch_sh, sh_sh, ch_ch;
  };
  [[nodiscard]] Depth ratios(const Component& c, double zeta) const;
  // ζ used for kinematics at z, or false when the point is above the local surface.
  [[nodiscard]] bool kinematic_zeta(const plugin::Point3& p, double t, double& zeta) const;

  std::vector<Component> components_;
  std::vector<double> cos_b_, sin_b_;
  // Structure of arrays for the batch elevations: a_i, k_i cos β_i, k_i sin β_i, ω_i, φ_i.
  std::vector<double> amp_, kx_, ky_, omega_, phase_;
  double level_, depth_, density_, gravity_;
  double amplitude_sum_ = 0;
};

}  // namespace scn::env
