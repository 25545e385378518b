#pragma once
// Quasi-static elastic catenary of one mooring line in its vertical plane (Irvine, *Cable
// Structures*, 1981, ch. 2), with an optional seabed under the anchor.
//
// The line runs from the anchor (lower end, origin of the plane) to the fairlead at horizontal
// span X ≥ 0 and height Z above the anchor. Unknowns: the fairlead tension components H
// (horizontal, ≥ 0, pulling the fairlead towards the anchor) and V (vertical, pulling it down).
// Line data: unstretched length L (m), submerged weight per metre w (N/m), axial stiffness EA (N).
//
// Fully suspended (the anchor end carries V_A = V − w L, any sign), a = V/H, b = (V − wL)/H:
//   X = (H/w) [asinh a − asinh b] + H L / EA
//   Z = (H/w) [√(1+a²) − √(1+b²)] + (V L − w L²/2) / EA
// Touching the seabed (seabed contact on, V < w L): suspended length L_s = V/w, laid length
// L_B = L − L_s, the laid part straight on the seabed carrying H only (no vertical load):
//   X = L_B + (H/w) asinh a + H L_s / EA + X_f
//   Z = (H/w) [√(1+a²) − 1] + V² / (2 EA w)
// with the stretch of the laid part X_f = H L_B / EA without friction; with a seabed friction
// coefficient μ the tension falls linearly from H at the touch-down point towards the anchor,
// T(s) = max(H − μ w (L_B − s), 0), so X_f = ∫ T/EA ds over the laid part and the anchor
// feels H_A = max(H − μ w L_B, 0).
// A weightless line (w = 0) is a straight elastic bar: T = EA max(l/L − 1, 0), l = √(X²+Z²).
// A line so slack that the laid part cannot lie straight (X + Z ≤ L roughly) hangs vertically
// over the touch-down point: H = 0, V from Z = V/w + V²/(2 EA w).
//
// The solver is Newton's method on (H, V) with the analytic Jacobian (the flexibility matrix
// ∂(X, Z)/∂(H, V), symmetric without friction), a damped step that keeps H > 0 and reduces
// the residual, warm-started from a previous solution; if it fails it falls back to nested
// bisection (for each H, Z is increasing in V; along the solution of the Z equation X is
// increasing in H). Cold starts use the initial estimate of Peyrot and Goulois (1979).
#include <array>

namespace scn::marine {

struct CatenaryLine {
  double length = 0;     ///< L, unstretched (m), > 0
  double weight = 0;     ///< w, submerged weight per metre (N/m), ≥ 0
  double EA = 0;         ///< axial stiffness (N), > 0
  bool seabed = true;    ///< the anchor lies on a horizontal seabed the line may rest on
  double friction = 0;   ///< seabed friction coefficient μ (≥ 0), laid part only
};

struct CatenarySolution {
  enum class Regime { suspended, touchdown, slack_vertical, straight };
  double H = 0;            ///< horizontal fairlead tension (N)
  double V = 0;            ///< vertical fairlead tension (N), positive pulling the fairlead down
  double anchor_H = 0;     ///< horizontal force at the anchor (N)
  double anchor_V = 0;     ///< vertical force at the anchor (N), positive pulling the anchor up
  double laid_length = 0;  ///< unstretched length resting on the seabed (m)
  Regime regime = Regime::suspended;
  int iterations = 0;      ///< Newton iterations of the last solve
  bool converged = false;
  bool fallback = false;   ///< the bisection fallback was used
  double X = 0, Z = 0;     ///< the geometry solved for (m)
  std::array<double, 4> flexibility{};  ///< ∂(X, Z)/∂(H, V) near the solution (Newton), for the next warm start
  /// Fairlead tension √(H² + V²) (N).
  [[nodiscard]] double tension() const;
  /// Angle of the line above the horizontal at the anchor (rad), 0 when it leaves tangent to the seabed.
  [[nodiscard]] double anchor_angle() const;
};

struct CatenaryOptions {
  double tolerance = 1e-10;  ///< on the residuals of X and Z, relative to L
  int max_iterations = 50;
};

/// The geometry (X, Z) the equations give for the fairlead tensions (H, V) (H > 0).
std::array<double, 2> catenary_geometry(const CatenaryLine& line, double H, double V);

/// The flexibility matrix ∂(X, Z)/∂(H, V) at (H, V), row-major {dX/dH, dX/dV, dZ/dH, dZ/dV} (m/N).
std::array<double, 4> catenary_flexibility(const CatenaryLine& line, double H, double V);

/// Solves for the fairlead tensions at span X ≥ 0 and height Z. `warm` (a previous solution of
/// the same line, or null) is the starting point: one Newton step from it with its stored
/// flexibility, (H, V) += flexibility⁻¹ (X − X_warm, Z − Z_warm), before the first evaluation. Never throws for valid line data; returns
/// converged = false (with the best estimate) if neither method meets the tolerance.
CatenarySolution solve_catenary(const CatenaryLine& line, double X, double Z, const CatenarySolution* warm = nullptr,
                                const CatenaryOptions& options = {});
/// The same, into `s`: warm-started from `s` itself when `warm` (the mooring's per-line state
/// is solved where it lives, without copying the solution).
void solve_catenary_in_place(const CatenaryLine& line, double X, double Z, CatenarySolution& s, bool warm,
                             const CatenaryOptions& o = {});

/// Stiffness of the fairlead in the line plane, ∂(H, V)/∂(X, Z) (N/m), the inverse of the
/// flexibility at the solution (row-major as above). For a slack vertical line, {0, 0, 0, dV/dZ}.
std::array<double, 4> catenary_stiffness(const CatenaryLine& line, const CatenarySolution& s);

}  // namespace scn::marine
