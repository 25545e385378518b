#pragma once
// Static equilibrium of a World before its dynamics start.
//
// Unknowns: the free velocity coordinates (every coordinate not held). Held coordinates stay
// at their given positions (joints driven by an action). With v = 0 and q̈ = 0 the residual
// generalized force on the free coordinates is
//   r(q) = −F(t, q, 0)|_free          (N on translations, N·m on rotations)
// with F from World::generalized_forces (M q̈ + F = 0), so r = 0 is equilibrium. Increments
// live in the tangent space (δ of size nv, applied by World::integrate_configuration: exact
// for the quaternions of free and spherical joints).
//
// Method (as OrcaFlex's statics):
//   1. Newton: K δ = −r with K = ∂r/∂δ by forward differences; δ = −K⁺ r by a truncated SVD
//      (singular values below sv_cutoff·σ_max dropped: directions nothing holds, e.g. the yaw
//      of a block hung on one wire); backtracking line search on the scaled ‖r‖.
//   2. When Newton stalls (no descent, or slack wires leave nothing to push against): damped
//      dynamic relaxation, M_ff q̈ = r(q, v) with kinetic-energy damping (v = 0 at every peak
//      of ½ vᵀ M v), step from the stiffest mode ω_max of (K, M_ff); then Newton again.
// Converged when |r_i| ≤ tolerance·W on translations and tolerance·W·1 m on rotations, W the
// weight scale (Σ m_i · |g| over the movable bodies).
// Afterwards every wire must be within max_wire_strain: a wire stretched further cannot really
// reach what it holds, and the solve reports it as a failure naming the bodies and the wires.
#include <scn/mbd/forces.hpp>

#include <string>
#include <vector>

namespace scn::solve {

struct StaticsOptions {
  double time = 0.0;              ///< t at which forces are evaluated (s)
  double gravity = 9.80665;       ///< |g| for the weight scale W (m/s²); 0: W from 1 m/s²
  double tolerance = 1e-10;       ///< relative to W (and W·1 m on rotations)
  int max_newton = 40;            ///< iterations per Newton phase
  int max_phases = 4;             ///< Newton / relaxation alternations
  int max_relaxation_steps = 4000;
  double sv_cutoff = 1e-9;        ///< relative singular-value cut of K
  double fd_step = 1e-6;          ///< finite-difference increment (m or rad)
  double max_wire_strain = 0.05;  ///< (l − L0)/L0 beyond which a wire cannot reach
};

/// One wire at the equilibrium.
struct StaticWire {
  std::string name;
  double tension = 0;     ///< total over the parts (N)
  double strain = 0;      ///< (l − L0)/L0
  double elongation = 0;  ///< l − L0 (m)
  bool slack = false;
};

struct StaticsResult {
  bool converged = false;
  double residual = 0;            ///< max |r_i| over the free coordinates (N or N·m)
  std::string residual_at;        ///< the coordinate of that maximum ("Block z", "J2")
  int iterations = 0;             ///< Newton iterations plus relaxation steps
  int newton_iterations = 0, relaxation_steps = 0;
  std::string method;             ///< "newton", "newton+relaxation+newton", "none" …
  double seconds = 0;             ///< wall time
  std::vector<std::string> unconstrained;  ///< free coordinates nothing holds (at the end)
  std::vector<StaticWire> wires;
  std::string message;            ///< when !converged: what did not balance and where
  mbd::VecX x;                    ///< [q; 0] at the equilibrium (the last iterate when failed)
};

/// held[k] for each velocity coordinate k (size nv): true keeps it at x0's position.
/// x0 = [q; v] (v is ignored): the starting guess. The world is left evaluated at result.x.
StaticsResult solve_statics(mbd::World& world, mbd::ConstVecRef x0, const std::vector<bool>& held,
                            const StaticsOptions& options = {});

/// Held mask (size nv) with every coordinate of the given joints held; joints as (multibody,
/// joint index) pairs.
std::vector<bool> held_mask(const mbd::World& world, const std::vector<std::pair<int, int>>& joints);

/// Name of velocity coordinate k: "J1" for a one-coordinate joint, "J.0", "J.1" for others,
/// "Block x" … "Block rz" (body axes) for a floating body's free joint.
std::string coordinate_name(const mbd::World& world, int k);

}  // namespace scn::solve
