#pragma once
// State-space approximation of the radiation memory, fitted in the frequency domain.
//
// The memory term ∫ K(τ) ξ̇(t − τ) dτ has the transfer function
//   K̂_ij(iω) = B_ij(ω) + iω (A_ij(ω) − A∞_ij)
// (Perez & Fossen 2008). Each pair with a kernel is fitted by a rational function
//   K̂(s) ≈ P(s) / Q(s),  deg P = n − 1, deg Q = n, P(0) = 0,
// by the Sanathanan–Koerner iteration of weighted linear least squares on the file's
// frequencies. The constraints carry the physics: P(0) = 0 gives no damping at zero frequency
// (a steady drift is neither resisted nor driven by radiation), relative degree one gives a
// finite K(0).
//   - Degrees of freedom coupled by a kernel (surge–pitch, sway–roll) form a group whose
//     entries share one denominator, so a linear relation between entries (a rank-one block,
//     as for forces through one point) holds in the fit too.
//   - Poles in the right half-plane are reflected; a fit with a lightly damped pole above the
//     band (a resonance the data do not show) is not used; the residues are refitted for the
//     final poles under the constraint K̂(0) = 0.
//   - The order is the lowest n in [2, max_order] whose every entry is within `tolerance` of
//     the data (the largest error over the band relative to the entry's peak).
//   - The band ends below the first sign of an irregular frequency of the BEM solution (a
//     negative damping, or an added mass that rises back above A∞) and is narrowed by tenths
//     until the fit is within tolerance, down to three times the highest damping peak.
//   - Passivity: where the Hermitian part of a group's block has a negative eigenvalue −δ(ω),
//     its diagonal gets D s/(s + ω_c) with D the least that covers δ, ω_c chosen to disturb
//     the fit least: passive at every frequency, still no damping at zero frequency.
// The realisation is modal: one real block per pole or complex pair, so its conditioning does
// not grow with the order.
//
// A realisation is passive when the Hermitian part of the 6×6 K̂(iω) is positive
// semi-definite at every ω: the radiation memory then never feeds energy into the body.
// `passivity` measures it on a dense frequency grid. An order-2 fit of a surge kernel with a
// negative zero-frequency gain (as some files hold) fails it and makes a free body drift away
// ever faster.
#include "bem.hpp"

#include <complex>
#include <vector>

namespace scn::marine {

using Mat66c = Eigen::Matrix<std::complex<double>, 6, 6>;

/// The file's radiation transfer function K̂(iω_k)/ρ at its frequency ω_k.
Mat66c radiation_response(const BemBody& body, double omega_k, size_t k);

/// The frequency response Σ C (iω − A)⁻¹ B + D of a realisation, assembled as 6×6.
Mat66c response(const std::vector<StateSpacePair>& pairs, double omega);

struct PairFit {
  int i = 0, j = 0;
  int order = 0;       ///< number of states
  double error = 0.0;  ///< max |K̂_fit − K̂| over the file's frequencies / max |K̂|
  double shift = 0.0;  ///< the passivity shift D / max |K̂| (diagonal pairs)
};



struct Passivity {
  double worst = 0.0;  ///< least eigenvalue of (K̂ + K̂ᴴ)/2 over the grid, relative to max |K̂|
  double omega = 0.0;  ///< where
  int dof = -1;        ///< the degree of freedom (0–5) that dominates its eigenvector
};

/// The passivity margin of a realisation over 600 frequencies log-spaced from w_lo to w_hi.
Passivity passivity(const std::vector<StateSpacePair>& pairs, double w_lo, double w_hi);

struct RadiationFit {
  std::vector<StateSpacePair> pairs;
  std::vector<PairFit> report;
  Passivity passivity;  ///< of the assembled 6×6, from a hundredth of the lowest to ten times the highest frequency
  double max_frequency = 0.0;  ///< the top of the fitted band (rad/s)
  double error = 0.0;          ///< the largest pair error
};

/// Fits every pair of body `body` whose K̂ exceeds 1e-6 of the body's largest. Throws BemError
/// when a diagonal pair has no passive stable fit up to `max_order`.
RadiationFit fit_radiation(const BemData& data, int body, double tolerance = 0.02, int max_order = 10);

}  // namespace scn::marine
