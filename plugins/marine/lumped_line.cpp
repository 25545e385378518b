// Lumped-mass dynamic mooring line (see lumped_line.hpp).
#include "lumped_line.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace scn::marine {

namespace {
constexpr double kPi = std::numbers::pi;
}

LumpedLine::LumpedLine(const LumpedLineData& data) : d_(data) {
  if (d_.segments < 1) throw std::invalid_argument("lumped line: at least 1 segment");
  if (!(d_.length > 0) || !(d_.EA > 0) || !(d_.mass_per_length > 0))
    throw std::invalid_argument("lumped line: length, EA and mass per length must be > 0");
  const int n = d_.segments;
  l_ = d_.length / n;
  m_ = d_.mass_per_length * l_;
  vol_ = kPi * d_.diameter * d_.diameter / 4.0 * l_;
  kb_ = d_.seabed_stiffness > 0 ? d_.seabed_stiffness : std::max(d_.weight, 0.0) / 0.01;
  cb_ = d_.seabed_damping >= 0 ? d_.seabed_damping : 2.0 * std::sqrt(kb_ * d_.mass_per_length);
  if (!d_.seabed) kb_ = cb_ = 0.0;
  const double omega = std::sqrt(4.0 * d_.EA / (l_ * m_) + kb_ / d_.mass_per_length);
  const double zeta = (4.0 * d_.internal_damping / l_ + cb_ * l_) / (2.0 * m_ * omega);
  h_ = 0.25 * (2.0 / omega) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  x_.assign(n + 1, Vec3::Zero());
  v_.assign(n + 1, Vec3::Zero());
  f_.assign(n + 1, Vec3::Zero());
  q_.assign(n, Vec3::UnitX());
  T_.assign(n, 0.0);
}

void LumpedLine::place_on_catenary(const Vec3& anchor, const Vec3& fairlead, const CatenaryLine& line,
                                   const CatenarySolution& s) {
  const int n = d_.segments;
  const Vec3 r = fairlead - anchor;
  const double X = std::hypot(r.x(), r.y()), Z = r.z();
  const Vec3 eh = X > 0 ? Vec3(r.x() / X, r.y() / X, 0.0) : Vec3::UnitX();
  const double L = line.length, w = line.weight, EA = line.EA, H = s.H;
  using R = CatenarySolution::Regime;
  for (int i = 0; i <= n; ++i) {
    const double si = L * i / n;
    double x = 0, z = 0;
    if (s.regime == R::straight || w <= 0 || (H <= 0 && s.regime != R::slack_vertical)) {
      x = X * i / n;
      z = Z * i / n;
    } else if (s.regime == R::slack_vertical) {
      const double LB = s.laid_length;
      if (si <= LB) {
        x = LB > 0 ? X * si / LB : X;
      } else {
        const double u = si - LB;  // up the vertical part, bottom tension w (u' …)
        x = X;
        const double Ls = L - LB;
        z = u + (w * Ls * u - 0.5 * w * u * u) / EA;  // stretch under T(u) = w (Ls − u)
      }
    } else {
      const double LB = s.regime == R::touchdown ? s.laid_length : 0.0;
      const double V0 = s.regime == R::touchdown ? 0.0 : s.anchor_V;
      const double x0 = LB * (1.0 + H / EA);
      if (si <= LB) {
        x = si * (1.0 + H / EA);
      } else {
        const double u = si - LB, Vs = V0 + w * u;
        x = x0 + (H / w) * (std::asinh(Vs / H) - std::asinh(V0 / H)) + H * u / EA;
        z = (H / w) * (std::hypot(1.0, Vs / H) - std::hypot(1.0, V0 / H)) + (V0 * u + 0.5 * w * u * u) / EA;
      }
    }
    x_[i] = anchor + x * eh + z * Vec3::UnitZ();
    v_[i].setZero();
  }
  x_[0] = anchor;
  x_[n] = fairlead;
  forces();
}

void LumpedLine::set_ends(const Vec3& anchor, const Vec3& anchor_velocity, const Vec3& fairlead,
                          const Vec3& fairlead_velocity) {
  const int n = d_.segments;
  x_[0] = anchor;
  v_[0] = anchor_velocity;
  x_[n] = fairlead;
  v_[n] = fairlead_velocity;
  forces();
}

void LumpedLine::set_state(const std::vector<Vec3>& x, const std::vector<Vec3>& v) {
  if (x.size() != x_.size() || v.size() != v_.size()) throw std::invalid_argument("lumped line: N + 1 nodes expected");
  x_ = x;
  v_ = v;
  forces();
}

void LumpedLine::forces() {
  const int n = d_.segments;
  const double EA = d_.EA, BA = d_.internal_damping;
  for (int j = 0; j < n; ++j) {
    const Vec3 r = x_[j + 1] - x_[j];
    const double len = r.norm();
    const Vec3 q = len > 0 ? Vec3(r / len) : q_[j];
    const double strain_rate = q.dot(v_[j + 1] - v_[j]) / l_;
    q_[j] = q;
    T_[j] = EA * std::max(len / l_ - 1.0, 0.0) + BA * strain_rate;
  }
  const double rho = d_.density, dia = d_.diameter;
  const double cn = 0.5 * rho * dia * l_ * d_.Cd_n, ct = 0.5 * rho * kPi * dia * l_ * d_.Cd_t;
  for (int i = 1; i < n; ++i) {
    Vec3 f = T_[i] * q_[i] - T_[i - 1] * q_[i - 1];
    f.z() -= d_.weight * l_;
    if (cn > 0 || ct > 0) {
      Vec3 t = x_[i + 1] - x_[i - 1];
      const double tn = t.norm();
      t = tn > 0 ? Vec3(t / tn) : q_[i];
      const Vec3 vt = v_[i].dot(t) * t, vn = v_[i] - vt;
      f -= cn * vn.norm() * vn + ct * vt.norm() * vt;
    }
    const double pen = d_.seabed_z - x_[i].z();
    if (kb_ > 0 && pen > 0) f.z() += l_ * (kb_ * pen - cb_ * v_[i].z());
    f_[i] = f;
  }
}

void LumpedLine::step(double h) {
  kick_drift(h);
  forces();
}

void LumpedLine::kick_drift(double h) {
  const int n = d_.segments;
  const double an = m_ + d_.density * vol_ * d_.Ca_n, at = m_ + d_.density * vol_ * d_.Ca_t;
  const bool iso = an == at;
  for (int i = 1; i < n; ++i) {
    Vec3 a = f_[i] / an;
    if (!iso) {  // M⁻¹ = (1/a_n)(I − t tᵀ) + (1/a_t) t tᵀ
      Vec3 t = x_[i + 1] - x_[i - 1];
      const double tn = t.norm();
      if (tn > 0) {
        t /= tn;
        a += (f_[i].dot(t) * (1.0 / at - 1.0 / an)) * t;
      }
    }
    v_[i] += h * a;
  }
  for (int i = 1; i < n; ++i) x_[i] += h * v_[i];
}

void LumpedLine::advance(double duration, const Vec3& anchor1, const Vec3& anchor_velocity, const Vec3& fairlead1,
                         const Vec3& fairlead_velocity) {
  const int n = d_.segments;
  if (!(duration > 0)) {
    set_ends(anchor1, anchor_velocity, fairlead1, fairlead_velocity);
    return;
  }
  const int k = std::max(1, static_cast<int>(std::ceil(duration / h_ - 1e-9)));
  const double h = duration / k;
  const Vec3 a0 = x_[0], f0 = x_[n];
  for (int s = 1; s <= k; ++s) {
    // the ends at the end of the sub-step (linear in time): their velocity is the chord's
    const double u = static_cast<double>(s) / k;
    v_[0] = (anchor1 - a0) / duration;
    v_[n] = (fairlead1 - f0) / duration;
    kick_drift(h);
    x_[0] = a0 + u * (anchor1 - a0);
    x_[n] = f0 + u * (fairlead1 - f0);
    forces();
  }
  set_ends(anchor1, anchor_velocity, fairlead1, fairlead_velocity);
}

double LumpedLine::settle(double max_time) {
  const double tol = 1e-6 * std::max(d_.weight * l_, 1e-9 * d_.EA);
  double ke_prev = 0.0;
  for (double t = 0.0; t < max_time; t += h_) {
    step(h_);
    double ke = 0.0;
    for (const Vec3& v : v_) ke += v.squaredNorm();
    if (ke < ke_prev) {
      for (int i = 1; i < d_.segments; ++i) v_[i].setZero();
      forces();
      ke = 0.0;
    }
    ke_prev = ke;
    if (ke == 0.0 && residual() < tol) break;
  }
  return residual();
}

LumpedLine::Vec3 LumpedLine::fairlead_force() const {
  const int n = d_.segments;
  Vec3 f = -T_[n - 1] * q_[n - 1];
  f.z() -= 0.5 * d_.weight * l_;
  return f;
}

LumpedLine::Vec3 LumpedLine::anchor_force() const {
  Vec3 f = T_[0] * q_[0];
  f.z() -= 0.5 * d_.weight * l_;
  return f;
}

double LumpedLine::tension(int j) const { return T_[static_cast<std::size_t>(j)]; }

double LumpedLine::laid_length() const {
  if (!d_.seabed) return 0.0;
  const double tol = 1e-6 * l_;
  double laid = 0;
  for (int j = 0; j < d_.segments; ++j)
    if (x_[j].z() <= d_.seabed_z + tol && x_[j + 1].z() <= d_.seabed_z + tol) laid += l_;
  return laid;
}

double LumpedLine::energy() const {
  const int n = d_.segments;
  const double an = m_ + d_.density * vol_ * d_.Ca_n, at = m_ + d_.density * vol_ * d_.Ca_t;
  double e = 0;
  for (int i = 1; i < n; ++i) {
    Vec3 t = x_[i + 1] - x_[i - 1];
    const double tn = t.norm();
    t = tn > 0 ? Vec3(t / tn) : q_[i];
    const double vt = v_[i].dot(t);
    e += 0.5 * (an * (v_[i].squaredNorm() - vt * vt) + at * vt * vt);
    e += d_.weight * l_ * x_[i].z();
    const double pen = d_.seabed_z - x_[i].z();
    if (kb_ > 0 && pen > 0) e += 0.5 * l_ * kb_ * pen * pen;
  }
  for (int j = 0; j < n; ++j) {
    const double eps = std::max((x_[j + 1] - x_[j]).norm() / l_ - 1.0, 0.0);
    e += 0.5 * d_.EA * l_ * eps * eps;
  }
  return e;
}

double LumpedLine::residual() const {
  double r = 0;
  for (int i = 1; i < d_.segments; ++i) r = std::max(r, f_[i].norm());
  return r;
}

}  // namespace scn::marine
