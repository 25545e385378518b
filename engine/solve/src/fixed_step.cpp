// Fixed-step methods with event location by bracketing on a cubic Hermite interpolant.
#include "fixed_step.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace scn::solve::detail {

namespace {
bool crosses(double g0, double g1, Direction d) {
  if (g0 == 0.0) return false;  // just fired here, or started on the surface: no re-fire
  const bool rising = g0 < 0.0 && g1 >= 0.0;
  const bool falling = g0 > 0.0 && g1 <= 0.0;
  switch (d) {
    case Direction::rising: return rising;
    case Direction::falling: return falling;
    case Direction::either: return rising || falling;
  }
  return false;
}
}  // namespace

FixedStep::FixedStep(std::string name, DynamicSystem& sys, const IntegratorOptions& opt)
    : Integrator(std::move(name), sys, opt),
      x0_(VecX::Zero(sys.nx())), f0_(VecX::Zero(sys.nx())), f1_(VecX::Zero(sys.nx())),
      xi_(VecX::Zero(sys.nx())) {}

void FixedStep::do_reset() {
  on_reset();
  gprev_.resize(num_events());
  for (int i = 0; i < num_events(); ++i) gprev_[i] = eval_event(i, t_, x_);
}

void FixedStep::do_events_changed() {
  gprev_.resize(num_events());
  gnew_.resize(num_events());
  for (int i = 0; i < num_events(); ++i) gprev_[i] = eval_event(i, t_, x_);
}

void FixedStep::save() {
  t0_ = t_;
  x0_ = x_;
  have_f_ = false;
  on_save();
}

void FixedStep::step_derivatives() {
  if (have_f_) return;
  sys_.rhs(t0_, x0_, f0_);
  sys_.rhs(t_, x_, f1_);
  stats_.rhs_evaluations += 2;
  have_f_ = true;
}

void FixedStep::do_dense_output(double t, VecRef x) {
  const double tol = 1e-9 * std::max(1.0, std::abs(t_));
  if (t < t0_ - tol || t > t_ + tol) {
    std::ostringstream s;
    s << name() << ": dense output at t = " << t << " is outside the last step [" << t0_ << ", " << t_ << "]";
    throw IntegratorError(s.str());
  }
  if (t >= t_) {
    x = x_;
    return;
  }
  step_derivatives();
  interpolate(t);
  x = xi_;
}

void FixedStep::restore() {
  t_ = t0_;
  x_ = x0_;
  on_restore();
}

void FixedStep::interpolate(double t) {
  const double h = t_ - t0_;
  const double s = (t - t0_) / h, s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  xi_ = h00 * x0_ + (h10 * h) * f0_ + h01 * x_ + (h11 * h) * f1_;
  sys_.project(xi_);
}

double FixedStep::locate(int i, double ta, double ga, double tb, double gb) {
  // Illinois (modified regula falsi); returns the end of the final bracket past the crossing.
  int side = 0;
  for (int it = 0; it < 200 && tb - ta > opt_.event_tol; ++it) {
    double tm = tb - gb * (tb - ta) / (gb - ga);
    if (!(tm > ta && tm < tb)) tm = 0.5 * (ta + tb);
    interpolate(tm);
    const double gm = eval_event(i, tm, xi_);
    if ((gm < 0.0) == (ga < 0.0) && gm != 0.0) {
      ta = tm; ga = gm;
      if (side == -1) gb *= 0.5;
      side = -1;
    } else {
      tb = tm; gb = gm;
      if (side == 1) ga *= 0.5;
      side = 1;
    }
  }
  return tb;
}

AdvanceResult FixedStep::do_advance(double t_out) {
  gnew_.resize(num_events());
  const double snap = 1e-12 * std::max(1.0, std::abs(t_out));
  while (t_ < t_out) {
    double h = opt_.step;
    bool partial = false;
    if (t_ + h > t_out - snap) {
      h = t_out - t_;
      partial = h < opt_.step * (1.0 - 1e-9);
    }
    save();
    if (partial) partial_step(h);
    else step(h);
    ++stats_.steps;
    if (std::abs(t_ - t_out) <= snap) t_ = t_out;
    if (num_events() == 0) {
      step_accepted(t0_, t_);
      continue;
    }
    int fired = -1;
    double t_event = t_;
    std::vector<std::pair<int, double>> crossed;  // (event, located time)
    for (int i = 0; i < num_events(); ++i) {
      gnew_[i] = eval_event(i, t_, x_);
      if (!crosses(gprev_[i], gnew_[i], event(i).direction)) continue;
      step_derivatives();
      const double te = locate(i, t0_, gprev_[i], t_, gnew_[i]);
      crossed.emplace_back(i, te);
      if (fired < 0 || te < t_event) { fired = i; t_event = te; }
    }
    if (fired < 0) {
      std::swap(gprev_, gnew_);
      step_accepted(t0_, t_);
      continue;
    }
    const double h_event = t_event - t0_;
    restore();
    if (h_event > 0.0) {
      save();
      event_step(h_event);
    }
    t_ = t_event;
    if (h_event > 0.0) step_accepted(t0_, t_);
    for (int i = 0; i < num_events(); ++i) gprev_[i] = eval_event(i, t_, x_);
    // Crossings located within the tolerance of the first happen together (two guards on
    // one observable, eight hoists stopping at once): all are reported, none is seen later.
    AdvanceResult r{t_, fired, {fired}};
    gprev_[fired] = 0.0;
    for (const auto& [i, te] : crossed)
      if (i != fired && te - t_event <= opt_.event_tol) {
        r.events.push_back(i);
        gprev_[i] = 0.0;
      }
    return r;
  }
  return {t_, -1, {}};
}

// ---- explicit Euler ----
void ExplicitEuler::on_reset() { f_ = VecX::Zero(sys_.nx()); }
void ExplicitEuler::step(double h) {
  sys_.rhs(t_, x_, f_);
  ++stats_.rhs_evaluations;
  x_ += h * f_;
  sys_.project(x_);
  t_ += h;
}

// ---- semi-implicit Euler ----
void SemiImplicitEuler::on_reset() {
  f_ = VecX::Zero(sys_.nx());
  q_ = VecX::Zero(sys_.nq());
  dv_ = VecX::Zero(sys_.nv());
}
void SemiImplicitEuler::step(double h) {
  const int nq = sys_.nq(), nv = sys_.nv(), nz = sys_.nz();
  sys_.rhs(t_, x_, f_);
  ++stats_.rhs_evaluations;
  x_.segment(nq, nv) += h * f_.segment(nq, nv);
  if (nz > 0) x_.tail(nz) += h * f_.tail(nz);  // element states: explicit Euler
  dv_ = h * x_.segment(nq, nv);
  q_ = x_.head(nq);
  sys_.integrate_configuration(q_, dv_, x_.head(nq));
  t_ += h;
}

// ---- RK4 ----
void Rk4Stepper::resize(int nx) {
  k1 = VecX::Zero(nx); k2 = VecX::Zero(nx); k3 = VecX::Zero(nx); k4 = VecX::Zero(nx); xs = VecX::Zero(nx);
}
void Rk4Stepper::step(DynamicSystem& sys, double& t, VecX& x, double h, bool have_k1) {
  if (!have_k1) sys.rhs(t, x, k1);
  xs = x + (0.5 * h) * k1;
  sys.rhs(t + 0.5 * h, xs, k2);
  xs = x + (0.5 * h) * k2;
  sys.rhs(t + 0.5 * h, xs, k3);
  xs = x + h * k3;
  sys.rhs(t + h, xs, k4);
  x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  sys.project(x);
  t += h;
}

void RungeKutta4::on_reset() { rk_.resize(sys_.nx()); }
void RungeKutta4::step(double h) {
  rk_.step(sys_, t_, x_, h, false);
  stats_.rhs_evaluations += 4;
}

// ---- Adams–Bashforth ----
AdamsBashforth::AdamsBashforth(int order, DynamicSystem& sys, const IntegratorOptions& opt)
    : FixedStep("ab" + std::to_string(order), sys, opt), order_(order) {}

void AdamsBashforth::on_reset() {
  rk_.resize(sys_.nx());
  hist_.assign(order_, VecX::Zero(sys_.nx()));
  count_ = 0;
  head_ = 0;
}

void AdamsBashforth::step(double h) {
  // f_n into the ring; hist_[(head_ - j) mod k] = f_{n-j}.
  head_ = (head_ + 1) % order_;
  sys_.rhs(t_, x_, hist_[head_]);
  ++stats_.rhs_evaluations;
  count_ = std::min(count_ + 1, order_);
  if (count_ < order_) {
    rk_.k1 = hist_[head_];
    rk_.step(sys_, t_, x_, h, true);
    stats_.rhs_evaluations += 3;
    return;
  }
  static const double kBeta[5][4] = {{0, 0, 0, 0}, {1, 0, 0, 0}, {1.5, -0.5, 0, 0},
                                     {23.0 / 12, -16.0 / 12, 5.0 / 12, 0},
                                     {55.0 / 24, -59.0 / 24, 37.0 / 24, -9.0 / 24}};
  for (int j = 0; j < order_; ++j) x_ += (h * kBeta[order_][j]) * hist_[(head_ - j + order_) % order_];
  sys_.project(x_);
  t_ += h;
}

void AdamsBashforth::partial_step(double h) {
  // A step shorter than h breaks the equal spacing: take it with RK4 and restart.
  rk_.step(sys_, t_, x_, h, false);
  stats_.rhs_evaluations += 4;
  count_ = 0;
  ++stats_.restarts;
}

void AdamsBashforth::on_save() {
  saved_count_ = count_;
  saved_head_ = head_;
}
void AdamsBashforth::on_restore() {
  count_ = saved_count_;
  head_ = saved_head_;
}

// ---- HHT-α ----
Hht::Hht(DynamicSystem& sys, const IntegratorOptions& opt) : FixedStep("hht", sys, opt) {
  alpha_ = opt.alpha;
  gamma_ = 0.5 - alpha_;
  beta_ = 0.25 * (1.0 - alpha_) * (1.0 - alpha_);
  if (sys.nz() > 0)
    throw IntegratorError("hht: the system has " + std::to_string(sys.nz()) +
                          " force-element states (a radiation state-space or a filter), which the "
                          "second-order form does not carry; use rk4, ab4, cvode_bdf or arkode_erk");
  const int nq = sys.nq(), nv = sys.nv();
  a_ = VecX::Zero(nv); a0_ = VecX::Zero(nv); qdd_ = VecX::Zero(nv); qdd0_ = VecX::Zero(nv); acc_ = VecX::Zero(nv); anew_ = VecX::Zero(nv); da_ = VecX::Zero(nv);
  Fn_ = VecX::Zero(nv); F1_ = VecX::Zero(nv); Fp_ = VecX::Zero(nv); r_ = VecX::Zero(nv);
  dq_ = VecX::Zero(nv); vp_ = VecX::Zero(nv); q1_ = VecX::Zero(nq); v1_ = VecX::Zero(nv); qp_ = VecX::Zero(nq);
  xdot_ = VecX::Zero(nq + nv);
  M_ = MatX::Zero(nv, nv); J_ = MatX::Zero(nv, nv);
  lu_ = Eigen::PartialPivLU<MatX>(nv);
}

void Hht::on_reset() {
  // Consistent accelerations at the (re)start: the system may have changed discontinuously.
  sys_.rhs(t_, x_, xdot_);
  ++stats_.rhs_evaluations;
  qdd_ = xdot_.tail(sys_.nv());
  a_ = qdd_;
}

void Hht::on_save() {
  a0_ = a_;
  qdd0_ = qdd_;
}
void Hht::on_restore() {
  a_ = a0_;
  qdd_ = qdd0_;
}

void Hht::trial(double h, const VecX& a) {
  const int nq = sys_.nq(), nv = sys_.nv();
  dq_ = h * x_.tail(nv) + (h * h * (0.5 - beta_)) * a_ + (h * h * beta_) * a;
  sys_.integrate_configuration(x_.head(nq), dq_, q1_);
  v1_ = x_.tail(nv) + (h * (1.0 - gamma_)) * a_ + (h * gamma_) * a;
}

void Hht::step(double h) {
  // HHT-α in the form of Arnold & Brüls (2007): the equations of motion hold at t_{n+1},
  //   M(q_{n+1}) q̈_{n+1} + F(t_{n+1}, q_{n+1}, v_{n+1}) = 0,
  // and the Newmark updates use the acceleration-like variable a_{n+1} = (1+α) q̈_{n+1} − α q̈_n.
  // For constant M this is Hilber's M a_{n+1} + (1+α)F_{n+1} − αF_n = 0; for M(q) it keeps
  // second order where that form drops to first.
  const int nq = sys_.nq(), nv = sys_.nv();
  const auto q = x_.head(nq);
  const auto v = x_.tail(nv);
  sys_.generalized_forces(t_, q, v, Fn_);
  // Iteration matrix M + (1+α)(γh ∂F/∂v + βh² ∂F/∂q), the derivatives by forward differences.
  sys_.mass_matrix(q, M_);
  J_ = M_;
  const double cv = (1.0 + alpha_) * gamma_ * h, cq = (1.0 + alpha_) * beta_ * h * h;
  for (int j = 0; j < nv; ++j) {
    const double ev = 1e-7 * std::max(1.0, std::abs(v(j)));
    vp_ = v;
    vp_(j) += ev;
    sys_.generalized_forces(t_, q, vp_, Fp_);
    J_.col(j) += (cv / ev) * (Fp_ - Fn_);
    const double eq = 1e-7;
    dq_.setZero();
    dq_(j) = eq;
    sys_.integrate_configuration(q, dq_, qp_);
    sys_.generalized_forces(t_, qp_, v, Fp_);
    J_.col(j) += (cq / eq) * (Fp_ - Fn_);
  }
  stats_.rhs_evaluations += 1 + 2 * nv;
  lu_.compute(J_);
  anew_ = qdd_;  // unknown: q̈_{n+1}
  bool converged = false;
  for (int it = 0; it < opt_.max_newton; ++it) {
    acc_ = (1.0 + alpha_) * anew_ - alpha_ * qdd_;
    trial(h, acc_);
    sys_.generalized_forces(t_ + h, q1_, v1_, F1_);
    sys_.mass_matrix(q1_, M_);
    ++stats_.rhs_evaluations;
    r_.noalias() = M_ * anew_;
    r_ += F1_;
    da_.noalias() = lu_.solve(r_);
    anew_ -= da_;
    if (da_.lpNorm<Eigen::Infinity>() <= opt_.newton_tol * (1.0 + anew_.lpNorm<Eigen::Infinity>())) {
      converged = true;
      break;
    }
  }
  if (!converged) {
    std::ostringstream s;
    s << "hht: Newton iteration did not converge in " << opt_.max_newton << " iterations at t = " << t_
      << " (h = " << h << "); reduce the step";
    throw std::runtime_error(s.str());
  }
  acc_ = (1.0 + alpha_) * anew_ - alpha_ * qdd_;
  trial(h, acc_);
  x_.head(nq) = q1_;
  x_.tail(nv) = v1_;
  a_ = acc_;
  qdd_ = anew_;
  t_ += h;
}

}  // namespace scn::solve::detail
