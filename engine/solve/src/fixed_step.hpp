#pragma once
// Fixed-step integrators (internal). See scn/solve/integrator.hpp for the methods.
#include <scn/solve/integrator.hpp>

#include <Eigen/LU>

#include <vector>

namespace scn::solve::detail {

/// Shared stepping loop with event location. A derived method implements step(h) from
/// (t_, x_), and keeps any extra per-step state restorable through on_save/on_restore.
class FixedStep : public Integrator {
 protected:
  FixedStep(std::string name, DynamicSystem& sys, const IntegratorOptions& opt);

 private:
  virtual void on_reset() = 0;
  virtual void step(double h) = 0;
  /// A step shorter than the nominal one (to land on an output time).
  virtual void partial_step(double h) { step(h); }
  /// The step from the saved state onto a located event.
  virtual void event_step(double h) { partial_step(h); }
  virtual void on_save() {}
  virtual void on_restore() {}

  void do_reset() final;
  void do_events_changed() final;
  AdvanceResult do_advance(double t_out) final;
  void do_dense_output(double t, VecRef x) final;
  Family family() const final { return Family::fixed_step; }
  /// Derivatives at both ends of the last step (for the Hermite interpolant), once per step.
  void step_derivatives();
  void save();
  void restore();
  void interpolate(double t);
  double locate(int i, double ta, double ga, double tb, double gb);

  double t0_ = 0.0;
  bool have_f_ = false;  // f0_, f1_ belong to the last step
  VecX x0_, f0_, f1_, xi_;
  std::vector<double> gprev_, gnew_;
};

class ExplicitEuler final : public FixedStep {
 public:
  ExplicitEuler(DynamicSystem& sys, const IntegratorOptions& opt) : FixedStep("euler", sys, opt) {}

 private:
  void on_reset() override;
  void step(double h) override;
  VecX f_;
};

class SemiImplicitEuler final : public FixedStep {
 public:
  SemiImplicitEuler(DynamicSystem& sys, const IntegratorOptions& opt)
      : FixedStep("semi_implicit_euler", sys, opt) {}

 private:
  void on_reset() override;
  void step(double h) override;
  VecX f_, q_, dv_;
};

struct Rk4Stepper {
  VecX k1, k2, k3, k4, xs;
  void resize(int nx);
  /// One classical RK4 step; k1 = f(t, x) already filled when have_k1.
  void step(DynamicSystem& sys, double& t, VecX& x, double h, bool have_k1);
};

class RungeKutta4 final : public FixedStep {
 public:
  RungeKutta4(DynamicSystem& sys, const IntegratorOptions& opt) : FixedStep("rk4", sys, opt) {}

 private:
  void on_reset() override;
  void step(double h) override;
  Rk4Stepper rk_;
};

class AdamsBashforth final : public FixedStep {
 public:
  AdamsBashforth(int order, DynamicSystem& sys, const IntegratorOptions& opt);

 private:
  void on_reset() override;
  void step(double h) override;
  void partial_step(double h) override;
  void on_save() override;
  void on_restore() override;
  int order_;
  Rk4Stepper rk_;
  std::vector<VecX> hist_;
  int count_ = 0, head_ = 0, saved_count_ = 0, saved_head_ = 0;
};

class Hht final : public FixedStep {
 public:
  Hht(DynamicSystem& sys, const IntegratorOptions& opt);

 private:
  void on_reset() override;
  void step(double h) override;
  void on_save() override;
  void on_restore() override;
  void trial(double h, const VecX& a);
  double alpha_, gamma_, beta_;
  VecX a_, a0_, qdd_, qdd0_, acc_, anew_, da_, Fn_, F1_, Fp_, r_, dq_, vp_, q1_, v1_, qp_, xdot_;
  MatX M_, J_;
  Eigen::PartialPivLU<MatX> lu_;
};

}  // namespace scn::solve::detail
