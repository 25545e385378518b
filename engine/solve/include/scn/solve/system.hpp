#pragma once
// The system an integrator advances: a first-order ODE ẋ = f(t, x) whose state
// x = [q; v] (nq + nv) lives partly on a manifold (unit quaternions), plus the second-order
// view M(q) q̈ + F(t, q, v) = 0 that implicit structural methods (HHT-α) use.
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
  int nx() const { return nq() + nv(); }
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
