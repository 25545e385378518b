#include <scn/solve/statics.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

namespace scn::solve {

using mbd::MatX;
using mbd::VecX;

std::vector<bool> held_mask(const mbd::World& world, const std::vector<std::pair<int, int>>& joints) {
  std::vector<bool> held(static_cast<std::size_t>(world.nv()), false);
  for (const auto& [mb, j] : joints) {
    const mbd::Model& m = world.model(mb);
    const int k0 = world.v_offset(mb) + m.idx_v(j);
    for (int k = 0; k < m.joint_nv(j); ++k) held[static_cast<std::size_t>(k0 + k)] = true;
  }
  return held;
}

namespace {

// (multibody, joint, coordinate within the joint) of velocity coordinate k.
struct Coord {
  int mb = 0, joint = 0, k = 0;
};

Coord locate(const mbd::World& w, int k) {
  for (int mb = 0; mb < w.num_multibodies(); ++mb) {
    const mbd::Model& m = w.model(mb);
    if (k < w.v_offset(mb) || k >= w.v_offset(mb) + m.nv()) continue;
    const int local = k - w.v_offset(mb);
    for (int j = 0; j < m.num_bodies(); ++j)
      if (local >= m.idx_v(j) && local < m.idx_v(j) + m.joint_nv(j)) return {mb, j, local - m.idx_v(j)};
  }
  return {};
}

bool rotational(const mbd::World& w, int k) {
  const Coord c = locate(w, k);
  switch (w.model(c.mb).joint_type(c.joint)) {
    case mbd::JointType::revolute: return true;
    case mbd::JointType::prismatic: return false;
    case mbd::JointType::cylindrical: return c.k == 0;
    case mbd::JointType::spherical: return true;
    case mbd::JointType::free: return c.k < 3;
    case mbd::JointType::fixed: return false;
  }
  return false;
}

std::string num(double v, const char* f = "%.3g") {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string body_name(const mbd::World& w, mbd::BodyRef b) {
  return b.is_ground() ? std::string("the ground") : w.model(b.multibody).body_name(b.body);
}

// The solver's state: free coordinates, scales and workspaces.
class Statics {
 public:
  Statics(mbd::World& w, const std::vector<bool>& held, const StaticsOptions& o) : w_(w), o_(o) {
    for (int k = 0; k < w.nv(); ++k)
      if (!held[static_cast<std::size_t>(k)]) free_.push_back(k);
    nf_ = static_cast<int>(free_.size());
    double mass = 0;
    for (int mb = 0; mb < w.num_multibodies(); ++mb)
      for (int i = 0; i < w.model(mb).num_bodies(); ++i) mass += w.model(mb).mass(i);
    weight_ = mass * (o.gravity > 0 ? o.gravity : 1.0);
    if (!(weight_ > 0)) weight_ = 1.0;
    tol_.resize(nf_);
    for (int i = 0; i < nf_; ++i) tol_(i) = o.tolerance * weight_;  // 1 m lever on rotations
    F_.resize(w.nv());
    zero_v_ = VecX::Zero(w.nv());
    dv_.resize(w.nv());
  }

  // r_f(q, v) = −F(q, v) on the free coordinates.
  void residual(const VecX& q, const VecX& v, VecX& r) {
    w_.generalized_forces(o_.time, q, v, F_);
    r.resize(nf_);
    for (int i = 0; i < nf_; ++i) r(i) = -F_(free_[static_cast<std::size_t>(i)]);
  }
  double scaled_norm(const VecX& r) const { return r.cwiseQuotient(tol_).norm(); }
  double scaled_max(const VecX& r) const { return r.cwiseQuotient(tol_).cwiseAbs().maxCoeff(); }
  bool converged(const VecX& r) const { return nf_ == 0 || scaled_max(r) <= 1.0; }

  // q ⊕ δ with δ given on the free coordinates.
  void step(const VecX& q, const VecX& delta_f, double alpha, VecX& out) {
    dv_.setZero();
    for (int i = 0; i < nf_; ++i) dv_(free_[static_cast<std::size_t>(i)]) = alpha * delta_f(i);
    out.resize(q.size());
    w_.integrate_configuration(q, dv_, out);
  }

  // K = ∂r/∂δ by forward differences (r at q given).
  void jacobian(const VecX& q, const VecX& r, MatX& K) {
    K.resize(nf_, nf_);
    VecX e = VecX::Zero(nf_), qp, rp;
    const double h = o_.fd_step;
    for (int j = 0; j < nf_; ++j) {
      e.setZero();
      e(j) = h;
      step(q, e, 1.0, qp);
      residual(qp, zero_v_, rp);
      K.col(j) = (rp - r) / h;
    }
    ++jacobians_;
  }

  // Newton with a truncated-SVD step and a backtracking line search. Returns true when it
  // converged; false when it stalled or ran out of iterations.
  bool newton(VecX& q, VecX& r, int& iterations) {
    MatX K;
    VecX qt, rt;
    for (int it = 0; it < o_.max_newton; ++it) {
      if (converged(r)) return true;
      jacobian(q, r, K);
      const VecX delta = solve_truncated(K, r);
      if (!(delta.cwiseAbs().maxCoeff() > 0)) return false;
      // Keep a step within 10 m and 0.5 rad: far from equilibrium the linear model is poor.
      double cap = 1.0;
      for (int i = 0; i < nf_; ++i) {
        const double lim = rotational_[static_cast<std::size_t>(i)] ? 0.5 : 10.0;
        cap = std::min(cap, lim / std::max(std::abs(delta(i)), 1e-300));
      }
      const double n0 = scaled_norm(r);
      bool accepted = false;
      for (double alpha = cap; alpha >= cap / 1024; alpha *= 0.5) {
        step(q, delta, alpha, qt);
        residual(qt, zero_v_, rt);
        if (std::isfinite(rt.sum()) && scaled_norm(rt) < (1.0 - 1e-4 * alpha) * n0) {
          q = qt;
          r = rt;
          accepted = true;
          break;
        }
      }
      ++iterations;
      if (!accepted) return converged(r);
    }
    return converged(r);
  }

  // δ = −K⁺ r, singular values below sv_cutoff·σ_max dropped (N and N·m rows: a 1 m lever).
  VecX solve_truncated(const MatX& K, const VecX& r) {
    Eigen::JacobiSVD<MatX> svd(K, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const VecX& s = svd.singularValues();
    const double smax = s.size() ? s(0) : 0.0;
    VecX ur = svd.matrixU().transpose() * r;
    VecX y = VecX::Zero(nf_);
    for (int i = 0; i < s.size(); ++i)
      if (s(i) > o_.sv_cutoff * smax && s(i) > 0) y(i) = ur(i) / s(i);
    return -(svd.matrixV() * y);
  }

  // Free coordinates (by name) that nothing holds: as many as K has dropped singular values,
  // those that take the largest part in the dropped subspace (the diagonal of its projector,
  // which does not depend on the basis an SVD happens to pick in a degenerate null space).
  std::vector<std::string> unconstrained(const MatX& K) const {
    std::vector<std::string> out;
    if (K.size() == 0) return out;
    Eigen::JacobiSVD<MatX> svd(K, Eigen::ComputeFullV);
    const VecX& s = svd.singularValues();
    VecX part = VecX::Zero(nf_);
    int k = 0;
    for (int i = 0; i < s.size(); ++i) {
      if (s(i) > o_.sv_cutoff * s(0) && s(0) > 0) continue;
      part += svd.matrixV().col(i).cwiseAbs2();
      ++k;
    }
    std::vector<int> order(static_cast<std::size_t>(nf_));
    for (int j = 0; j < nf_; ++j) order[static_cast<std::size_t>(j)] = j;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return part(a) > part(b); });
    order.resize(static_cast<std::size_t>(k));
    std::sort(order.begin(), order.end());  // in the coordinates' order
    for (int j : order) {
      const std::string n = coordinate_name(w_, free_[static_cast<std::size_t>(j)]);
      if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
    return out;
  }

  // Step of the relaxation from the stiffest mode at q: ω_max² = max eig(−K_sym, M_ff),
  // dt = 0.3/ω_max (symplectic Euler is stable below 2/ω), at most 0.05 s.
  double relaxation_step(const VecX& q, MatX& Mf) {
    MatX M(w_.nv(), w_.nv());
    w_.mass_matrix(q, M);
    for (int i = 0; i < nf_; ++i)
      for (int j = 0; j < nf_; ++j) Mf(i, j) = M(free_[static_cast<std::size_t>(i)], free_[static_cast<std::size_t>(j)]);
    VecX r0;
    residual(q, zero_v_, r0);
    MatX K;
    jacobian(q, r0, K);
    const MatX S = -0.5 * (K + K.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<MatX> eig(S, Mf, Eigen::EigenvaluesOnly);
    const double w2 = eig.info() == Eigen::Success && nf_ > 0 ? eig.eigenvalues().maxCoeff() : 0.0;
    return std::min(w2 > 0 ? 0.3 / std::sqrt(w2) : 0.05, 0.05);
  }

  // Damped dynamic relaxation: M_ff q̈ = r(q, v), symplectic Euler, kinetic-energy damping
  // (v = 0 at each peak of ½ vᵀ M v), no coordinate moving more than 1 cm (or 0.01 rad) a
  // step, the step renewed when the residual jumps (a wire comes taut, a contact closes).
  // Leaves at a peak where the residual fell below 1 % of where it started, or after
  // max_relaxation_steps. Returns the number of steps taken.
  int relax(VecX& q, VecX& r) {
    const int nv = w_.nv();
    VecX v = VecX::Zero(nv), vf = VecX::Zero(nf_), a, qn;
    MatX Mf(nf_, nf_);
    const double n_entry = scaled_norm(r);
    double dt = relaxation_step(q, Mf), n_ref = n_entry, ke_prev = 0.0;
    Eigen::LLT<MatX> llt(Mf);
    VecX q_best = q, r_best = r;
    double n_best = n_entry;
    int steps = 0;
    for (; steps < o_.max_relaxation_steps; ++steps) {
      a = llt.solve(r);
      vf += dt * a;
      double clip = 1.0;
      for (int i = 0; i < nf_; ++i) clip = std::min(clip, 0.01 / std::max(std::abs(vf(i)) * dt, 1e-300));
      vf *= clip;
      for (int i = 0; i < nf_; ++i) v(free_[static_cast<std::size_t>(i)]) = vf(i);
      step(q, vf, dt, qn);
      q = qn;
      const double ke = 0.5 * vf.dot(Mf * vf);
      residual(q, v, r);
      const double n = scaled_norm(r);
      if (!std::isfinite(n) || n > 1e3 * std::max(n_ref, n_best)) {  // unstable: back off, from rest
        q = q_best;
        vf.setZero();
        v.setZero();
        residual(q, zero_v_, r);
        dt = 0.25 * std::min(dt, relaxation_step(q, Mf));
        llt.compute(Mf);
        n_ref = scaled_norm(r);
        ke_prev = 0.0;
        continue;
      }
      if (n > 10 * n_ref || (steps + 1) % 200 == 0) {  // the stiffness changed: a new step
        dt = relaxation_step(q, Mf);
        llt.compute(Mf);
        n_ref = n;
      }
      if (ke < ke_prev) {  // past a peak of kinetic energy: stop, start from rest
        vf.setZero();
        v.setZero();
        residual(q, zero_v_, r);
        const double n0 = scaled_norm(r);
        if (n0 < n_best) {
          n_best = n0;
          q_best = q;
          r_best = r;
        }
        if (n0 < 1e-2 * n_entry || converged(r)) {
          ++steps;
          break;
        }
        ke_prev = 0.0;
        continue;
      }
      ke_prev = ke;
    }
    residual(q, zero_v_, r);
    if (scaled_norm(r) > n_best) {
      q = q_best;
      r = r_best;
    }
    return steps;
  }

  StaticsResult run(mbd::ConstVecRef x0) {
    const auto t0 = std::chrono::steady_clock::now();
    StaticsResult res;
    for (int i = 0; i < nf_; ++i) rotational_.push_back(rotational(w_, free_[static_cast<std::size_t>(i)]));
    VecX q = x0.head(w_.nq()), r;
    residual(q, zero_v_, r);
    std::vector<std::string> phases;
    bool ok = converged(r);
    if (ok) phases.push_back("none");
    for (int phase = 0; !ok && phase < o_.max_phases; ++phase) {
      phases.push_back("newton");
      ok = newton(q, r, res.newton_iterations);
      if (ok || phase + 1 == o_.max_phases) break;
      phases.push_back("relaxation");
      res.relaxation_steps += relax(q, r);
      ok = converged(r);
    }
    res.converged = ok;
    res.iterations = res.newton_iterations + res.relaxation_steps;
    res.method.clear();
    for (std::size_t i = 0; i < phases.size(); ++i) res.method += (i ? "+" : "") + phases[i];
    // Residual and where.
    if (nf_ > 0) {
      int imax = 0;
      r.cwiseQuotient(tol_).cwiseAbs().maxCoeff(&imax);
      res.residual = std::abs(r(imax));
      res.residual_at = coordinate_name(w_, free_[static_cast<std::size_t>(imax)]);
      MatX K;
      jacobian(q, r, K);
      res.unconstrained = unconstrained(K);
    }
    res.x = VecX::Zero(w_.nx());
    res.x.head(w_.nq()) = q;
    w_.update(o_.time, res.x);
    check_wires(res);
    if (!res.converged && res.message.empty()) {
      const bool loose = std::find(res.unconstrained.begin(), res.unconstrained.end(), res.residual_at) !=
                         res.unconstrained.end();
      res.message = "coordinate " + res.residual_at + ": residual " + num(res.residual) +
                    unit_of(res.residual_at) + " after " +
                    std::to_string(res.iterations) + " iterations (" + res.method + ")" +
                    (loose ? "; nothing holds it in that direction (add a wire, a joint or a contact, or drive it)"
                           : "; check the initial guess in init");
    }
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

 private:
  std::string unit_of(const std::string& coord) const {
    for (int i = 0; i < nf_; ++i)
      if (coordinate_name(w_, free_[static_cast<std::size_t>(i)]) == coord)
        return rotational_[static_cast<std::size_t>(i)] ? " N.m" : " N";
    return "";
  }

  // Wire tensions at the equilibrium; a wire stretched beyond the limit cannot reach.
  void check_wires(StaticsResult& res) const {
    std::map<std::string, std::vector<const StaticWire*>> over;  // body → wires
    double too_short = 0;
    for (int k = 0; k < w_.num_forces(); ++k) {
      const auto* wire = dynamic_cast<const mbd::Wire*>(&w_.force(k));
      if (wire == nullptr || !wire->enabled()) continue;
      StaticWire s;
      s.name = wire->name();
      s.tension = wire->total_tension();
      s.elongation = wire->elongation();
      s.strain = wire->elongation() / wire->unstretched_length(o_.time);
      s.slack = wire->slack();
      res.wires.push_back(s);
    }
    std::string names, strains;
    std::vector<std::string> bodies;
    int n_over = 0;
    for (int k = 0, i = 0; k < w_.num_forces(); ++k) {
      const auto* wire = dynamic_cast<const mbd::Wire*>(&w_.force(k));
      if (wire == nullptr || !wire->enabled()) continue;
      const StaticWire& s = res.wires[static_cast<std::size_t>(i++)];
      if (!(s.strain > o_.max_wire_strain)) continue;
      ++n_over;
      too_short += s.elongation;
      names += (names.empty() ? "" : ", ") + s.name;
      strains += (strains.empty() ? "" : ", ") + s.name + " " + num(100 * s.strain) + " %";
      for (mbd::BodyRef b : {wire->end_a(), wire->end_b()}) {
        if (b.is_ground()) continue;
        const std::string n = body_name(w_, b);
        if (std::find(bodies.begin(), bodies.end(), n) == bodies.end()) bodies.push_back(n);
      }
    }
    if (n_over == 0) return;
    std::string who;
    for (const auto& b : bodies) who += (who.empty() ? "" : ", ") + b;
    res.converged = false;
    res.message = std::string(bodies.size() > 1 ? "bodies " : "body ") + who + ": the wire" + (n_over > 1 ? "s " : " ") +
                  names + " cannot reach " + (bodies.size() > 1 ? "them" : "it") + " (too short by " +
                  num(too_short) + " m: " + (n_over > 1 ? "they" : "it") + " would have to stretch " + strains +
                  ", more than " + num(100 * o_.max_wire_strain) +
                  " %); lengthen the wire or move what it hangs from, or set init { statics = off }";
  }

  mbd::World& w_;
  const StaticsOptions& o_;
  std::vector<int> free_;
  std::vector<bool> rotational_;
  int nf_ = 0;
  double weight_ = 1;
  VecX tol_, F_, zero_v_, dv_;
  int jacobians_ = 0;
};

}  // namespace

std::string coordinate_name(const mbd::World& w, int k) {
  const Coord c = locate(w, k);
  const mbd::Model& m = w.model(c.mb);
  if (m.joint_type(c.joint) == mbd::JointType::free) {
    static const char* axes[6] = {"rx", "ry", "rz", "x", "y", "z"};
    return m.body_name(c.joint) + " " + axes[c.k];
  }
  if (m.joint_nv(c.joint) == 1) return m.joint_name(c.joint);
  return m.joint_name(c.joint) + "." + std::to_string(c.k);
}

StaticsResult solve_statics(mbd::World& world, mbd::ConstVecRef x0, const std::vector<bool>& held,
                            const StaticsOptions& options) {
  if (x0.size() != world.nx() && x0.size() != world.nq())
    throw std::invalid_argument("statics: the initial state has " + std::to_string(x0.size()) +
                                " entries, the world needs " + std::to_string(world.nx()));
  if (held.size() != static_cast<std::size_t>(world.nv()))
    throw std::invalid_argument("statics: the held mask has " + std::to_string(held.size()) +
                                " entries, the world has " + std::to_string(world.nv()) + " velocity coordinates");
  Statics s(world, held, options);
  return s.run(x0);
}

}  // namespace scn::solve
