#include "step_check.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <map>
#include <sstream>

#include "scn/io/files.hpp"

namespace scn::runtime {
namespace {

using cd = std::complex<double>;

// Growth rate (1/s) of a mode λ at step h, or +inf outside a method's bound.
double growth(const std::string& method, cd lambda, double h) {
  const cd z = lambda * h;
  if (method == "rk4") return std::log(std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0)) / h;
  if (method == "euler") return std::log(std::abs(1.0 + z)) / h;
  const double bound = method == "semi_implicit_euler" ? 2.0 : method == "ab4" ? 0.3 : 0.5;
  return std::abs(z) <= bound ? 0.0 : INFINITY;
}

bool checked(const std::string& method) {
  return method == "rk4" || method == "euler" || method == "semi_implicit_euler" || method == "ab2" ||
         method == "ab3" || method == "ab4";
}

constexpr double kMaxGrowth = 0.05;  // 1/s

}  // namespace

void check_support_step(const RunSpec& spec, Plant& plant, const std::string& method, double step) {
  if (!checked(method) || !(step > 0)) return;
  std::map<std::string, std::vector<const ModuleSpec*>> on_body;  // in the order of the file
  std::vector<std::string> order;
  for (const ModuleSpec& m : spec.modules) {
    if (m.kind != "support" || m.target.empty()) continue;
    if (on_body[m.target].empty()) order.push_back(m.target);
    on_body[m.target].push_back(&m);
  }
  if (order.empty()) return;
  mbd::World& w = plant.world;
  const mbd::VecX q = plant.x0.head(w.nq()), v = plant.x0.tail(w.nv());
  mbd::MatX M(w.nv(), w.nv());
  w.mass_matrix(q, M);
  mbd::VecX F0(w.nv()), F(w.nv()), qp(w.nq());
  w.generalized_forces(0.0, q, v, F0);
  for (const std::string& body : order) {
    const auto it = plant.entities.find(body);
    if (it == plant.entities.end() || it->second.kind != plugin::TargetKind::body) continue;
    const mbd::BodyRef b = it->second.body;
    const mbd::Model& model = w.model(b.multibody);
    const int n = model.joint_nv(b.body);
    if (n == 0) continue;  // welded
    const int v0 = w.v_offset(b.multibody) + model.idx_v(b.body);
    mbd::MatX K(n, n), C(n, n);
    const double eq = 1e-7, ev = 1e-7;
    for (int k = 0; k < n; ++k) {
      mbd::VecX dv = mbd::VecX::Zero(w.nv());
      dv(v0 + k) = eq;
      w.integrate_configuration(q, dv, qp);
      w.generalized_forces(0.0, qp, v, F);
      K.col(k) = (F.segment(v0, n) - F0.segment(v0, n)) / eq;
      mbd::VecX vp = v;
      vp(v0 + k) += ev;
      w.generalized_forces(0.0, q, vp, F);
      C.col(k) = (F.segment(v0, n) - F0.segment(v0, n)) / ev;
    }
    const mbd::MatX Minv = M.block(v0, v0, n, n).inverse();
    mbd::MatX A = mbd::MatX::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Minv * K;
    A.bottomRightCorner(n, n) = -Minv * C;
    const Eigen::EigenSolver<mbd::MatX> es(A, false);
    if (es.info() != Eigen::Success) continue;
    const Eigen::VectorXcd lambda = es.eigenvalues();
    auto worst = [&](double h, cd* at) {
      double g = -INFINITY;
      for (int i = 0; i < lambda.size(); ++i) {
        const double gi = growth(method, lambda(i), h);
        if (gi > g) g = gi, *at = lambda(i);
      }
      return g;
    };
    cd bad;
    if (worst(step, &bad) <= kMaxGrowth) continue;
    double lo = 0.0, hi = step;  // the largest step that passes
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      cd dummy;
      (mid > 0 && worst(mid, &dummy) <= kMaxGrowth ? lo : hi) = mid;
    }
    std::string names;
    for (const ModuleSpec* m : on_body[body]) names += (names.empty() ? "" : ", ") + m->name;
    std::ostringstream os;
    const bool oscillation = std::abs(bad.imag()) > std::abs(bad.real());
    os << "support modules on body '" << body << "' (" << names << "): " << method << " at a step of "
       << io::format_number(step) << " s cannot integrate them: the motion on the supports has ";
    if (oscillation)
      os << "a mode of period " << io::format_number(2 * M_PI / std::abs(bad.imag())) << " s (|λ| = "
         << io::format_number(std::abs(bad)) << " 1/s, from the stiffness times the contact area)";
    else
      os << "a decay rate of " << io::format_number(std::abs(bad)) << " 1/s (from the damping, or the friction's μ·F_n/v_s)";
    os << "; take a step of at most " << io::format_number(lo) << " s, soften the supports (stiffness, damping), raise "
       << "slip_velocity, or use an implicit integrator (hht_alpha)";
    w.update(0.0, plant.x0);
    throw CompileError(on_body[body].front()->origin + os.str());
  }
  w.update(0.0, plant.x0);
}

}  // namespace scn::runtime
