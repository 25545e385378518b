#pragma once
// The system an integrator advances: a first-order ODE ẋ = f(t, x) whose state
// x = [q; v; z] (nq + nv + nz) lives partly on a manifold (unit quaternions; z are the force
// elements' own states, plain Euclidean), plus the second-order view M(q) q̈ + F(t, q, v) = 0
// that implicit structural methods (HHT-α) use. After every accepted step the integrator
// calls accept_step(t, x) (a sampled history must not see trial stages or rejected steps).
#include <Eigen/Core>

namespace scn::mbd {
class World;
}

namespace scn::solve {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using ConstVecRef = Eigen::Ref<const VecX>;
using VecRef = Eigen::Ref<VecX>;

class DynamicSystem {
 public:
  virtual ~DynamicSystem() = default;
  virtual int nq() const = 0;
  virtual int nv() const = 0;
  /// Additional first-order states after v (force-element states); 0 by default.
  virtual int nz() const { return 0; }
  int nx() const { return nq() + nv() + nz(); }
  /// The integrator accepted x at time t (end of a step, an event step or an output time).
  virtual void accept_step(double /*t*/, ConstVecRef /*x*/) {}
  /// ẋ = f(t, x).
  virtual void rhs(double t, ConstVecRef x, VecRef xdot) = 0;
  /// Maps x back onto the manifold (re-normalises quaternions).
  virtual void project(VecRef x) const = 0;
  /// q ⊕ dv (tangent increment of size nv).
  virtual void integrate_configuration(ConstVecRef q, ConstVecRef dv, VecRef q_out) const = 0;
  /// M(q), nv × nv.
  virtual void mass_matrix(ConstVecRef q, Eigen::Ref<MatX> M) = 0;
  /// F(t, q, v) with M q̈ + F = 0.
  virtual void generalized_forces(double t, ConstVecRef q, ConstVecRef v, VecRef F) = 0;
};

/// The World seen as a DynamicSystem (no copy; the world must outlive this).
class WorldSystem final : public DynamicSystem {
 public:
  explicit WorldSystem(mbd::World& w) : world_(w) {}
  int nq() const override;
  int nv() const override;
  int nz() const override;
  void accept_step(double t, ConstVecRef x) override;
  void rhs(double t, ConstVecRef x, VecRef xdot) override;
  void project(VecRef x) const override;
  void integrate_configuration(ConstVecRef q, ConstVecRef dv, VecRef q_out) const override;
  void mass_matrix(ConstVecRef q, Eigen::Ref<MatX> M) override;
  void generalized_forces(double t, ConstVecRef q, ConstVecRef v, VecRef F) override;
  mbd::World& world() { return world_; }

 private:
  mbd::World& world_;
};

}  // namespace scn::solve
