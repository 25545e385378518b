#pragma once
// Lumped-mass dynamic mooring line (after Hall and Goupee, "Validation of a lumped-mass
// mooring line model with DeepCwind semisubmersible model test data", Ocean Eng. 104, 2015):
// N segments of unstretched length l = L/N between N + 1 nodes; node 0 is the anchor end,
// node N the fairlead end, both prescribed by the bodies (or the world); nodes 1 … N−1 move.
//
// Segment j (nodes j, j+1), r = x_{j+1} − x_j, λ = |r|, q = r/λ:
//   T_j = EA max(λ/l − 1, 0) + BA (q · (v_{j+1} − v_j))/l        (N; tension only, BA internal damping N·s)
// Interior node i, tangent t = (x_{i+1} − x_{i−1})/|…|, volume V = π d²/4 · l:
//   mass matrix   M = (μ l + ρ V Ca_n)(I − t tᵀ) + (μ l + ρ V Ca_t) t tᵀ
//   forces        T_i q_i − T_{i−1} q_{i−1} − w l e_z                 (w submerged weight, N/m)
//                 − ½ ρ d l Cd_n |v_n| v_n − ½ ρ π d l Cd_t |v_t| v_t    (Morison drag, still water)
//                 + l (k_b (z_b − z) − c_b v_z) e_z   where z < z_b      (seabed, frictionless)
// Time stepping: semi-implicit (symplectic) Euler, v += h M⁻¹F(x, v), x += h v, on equal
// sub-steps no longer than the stable step estimate
//   h = ¼ (2/ω)(√(1 + ζ²) − ζ),  ω² = 4 EA/(l m) + k_b/μ,  ζ = (4 BA/l + c_b l)/(2 m ω),  m = μ l
// (ω bounds the highest mode of the chain of masses and springs; h = ½ √(m/k) undamped: a
// quarter of the linear stability limit, as the slack–taut switching of the tension-only
// segments gains energy near the limit).
// The force on the fairlead body is the pull of the last segment plus the weight of half a
// segment (the fairlead node's share); at the anchor likewise. Units SI.
#include <vector>

#include <scn/mbd/spatial.hpp>

#include "catenary.hpp"

namespace scn::marine {

struct LumpedLineData {
  int segments = 20;              ///< N ≥ 1
  double length = 0;              ///< L, unstretched (m)
  double EA = 0;                  ///< axial stiffness (N)
  double internal_damping = 0;    ///< BA (N·s), on the strain rate
  double mass_per_length = 0;     ///< μ (kg/m), > 0
  double weight = 0;              ///< w, submerged weight per metre (N/m)
  double diameter = 0;            ///< d, volume-equivalent (m): added mass and drag
  double density = 1025;          ///< ρ of the water (kg/m³)
  double Cd_n = 1.2, Cd_t = 0.0;  ///< drag coefficients, normal (on d) and tangential (on π d)
  double Ca_n = 1.0, Ca_t = 0.0;  ///< added-mass coefficients, normal and tangential
  bool seabed = false;            ///< seabed contact at z = seabed_z
  double seabed_z = 0;            ///< (m)
  double seabed_stiffness = 0;    ///< k_b per metre of line (N/m/m); 0: w / 1 cm
  double seabed_damping = -1;     ///< c_b per metre of line (N·s/m/m); < 0: critical, 2 √(k_b μ)
};

class LumpedLine {
 public:
  using Vec3 = mbd::Vec3;
  /// Throws std::invalid_argument on invalid data (N < 1, L, EA or μ not > 0).
  explicit LumpedLine(const LumpedLineData& data);

  const LumpedLineData& data() const { return d_; }
  int segments() const { return d_.segments; }
  const std::vector<Vec3>& positions() const { return x_; }
  const std::vector<Vec3>& velocities() const { return v_; }

  /// Places the nodes at rest on the elastic catenary `s` of `line` from anchor to fairlead
  /// (the laid part straight on the seabed), or on the straight line between them.
  void place_on_catenary(const Vec3& anchor, const Vec3& fairlead, const CatenaryLine& line, const CatenarySolution& s);
  /// Sets the end nodes (position and velocity) without moving the others.
  void set_ends(const Vec3& anchor, const Vec3& anchor_velocity, const Vec3& fairlead, const Vec3& fairlead_velocity);
  /// Sets every node (size N + 1 each).
  void set_state(const std::vector<Vec3>& x, const std::vector<Vec3>& v);

  /// The stable sub-step estimate h (s) above.
  double stable_step() const { return h_; }
  /// Advances by `duration` (s) in equal sub-steps ≤ stable_step(), the ends moving linearly
  /// from their current positions to (anchor1, fairlead1) with the given end velocities.
  void advance(double duration, const Vec3& anchor1, const Vec3& anchor_velocity, const Vec3& fairlead1,
               const Vec3& fairlead_velocity);
  /// One semi-implicit Euler sub-step of h (s) with the ends held where they are.
  void step(double h);
  /// The static shape for the current ends by dynamic relaxation with kinetic damping (the
  /// velocities zeroed whenever the kinetic energy stops growing), for at most `max_time` (s)
  /// of sub-steps; stops when the residual is below 1e-6 w l. Returns the residual (N).
  double settle(double max_time);

  /// Force of the line on the fairlead (N, world axes), and on the anchor.
  Vec3 fairlead_force() const;
  Vec3 anchor_force() const;
  /// Tension of segment j (N) at the current state.
  double tension(int j) const;
  /// Unstretched length of the segments with both nodes in contact with the seabed (m).
  double laid_length() const;
  /// Kinetic (with added mass) + elastic + submerged-weight potential + seabed spring energy (J).
  double energy() const;
  /// Largest |net force| on a moving node (N), the residual of the statics.
  double residual() const;

 private:
  void forces();            // (x, v) => f_ (net force on every node), T_, q_
  void kick_drift(double h);  // (f_, v, x) => v += h M⁻¹ f_, x += h v on the moving nodes
  LumpedLineData d_;
  double l_ = 0, m_ = 0, vol_ = 0, kb_ = 0, cb_ = 0, h_ = 0;
  std::vector<Vec3> x_, v_, f_, q_;
  std::vector<double> T_;
};

}  // namespace scn::marine
