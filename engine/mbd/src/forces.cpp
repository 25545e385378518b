#include <scn/mbd/forces.hpp>

#include <cmath>
#include <stdexcept>

namespace scn::mbd {

void Gravity::do_apply(const World& w, double, ForceAccumulator& acc) {
  for (int k = 0; k < w.num_multibodies(); ++k) {
    const Model& m = w.model(k);
    const Data& d = w.data(k);
    for (int i = 0; i < m.num_bodies(); ++i) {
      Vec6 f;
      f.tail<3>().noalias() = d.R[i].transpose() * (m.mass(i) * g_);
      f.head<3>() = m.com_internal(i).cross(f.tail<3>());
      acc.add_internal_wrench({k, i}, f);
    }
  }
}

double Gravity::do_potential_energy(const World& w, double) const {
  double V = 0.0;
  for (int k = 0; k < w.num_multibodies(); ++k) V += mbd::potential_energy(w.model(k), w.data(k), g_);
  return V;
}

Wire::Wire(std::string name, const World& w, BodyRef a, const Vec3& point_a, BodyRef b, const Vec3& point_b,
           const Params& p)
    : ForceElement(std::move(name)), a_(a), b_(b), pa_(point_a), pb_(point_b), p_(p), L0_(MotionProfile::hold(0.0, p.L0)) {
  const std::string n = "wire '" + this->name() + "'";
  if (!(p.EA > 0.0)) throw std::invalid_argument(n + ": EA must be > 0");
  if (!(p.damping >= 0.0)) throw std::invalid_argument(n + ": damping must be >= 0");
  if (p.parts < 1) throw std::invalid_argument(n + ": parts must be >= 1");
  if (!(p.L0 > 0.0)) throw std::invalid_argument(n + ": L0 must be > 0");
  if (!(p.sheave_efficiency > 0.0 && p.sheave_efficiency <= 1.0))
    throw std::invalid_argument(n + ": sheave efficiency must be in (0, 1]");
  if (!(p.max_line_pull > 0.0)) throw std::invalid_argument(n + ": max_line_pull must be > 0");
  if (!(p.max_rate > 0.0)) throw std::invalid_argument(n + ": max_rate must be > 0");
  if (a.is_ground() && b.is_ground()) throw std::invalid_argument(n + ": both ends on the ground");
  for (BodyRef r : {a, b})
    if (!r.is_ground() && (r.multibody >= w.num_multibodies() || r.body < 0 ||
                           r.body >= w.model(r.multibody).num_bodies()))
      throw std::invalid_argument(n + ": end on an unknown body");
}

void Wire::set_unstretched_length(double L0, double t) {
  if (!(L0 > 0.0)) throw std::invalid_argument("wire '" + name() + "': L0 must be > 0");
  const double rate = L0_.rate(t);
  L0_ = MotionProfile::move(t, L0, rate, rate, MotionProfile::kInfinity, std::nullopt);
  changed();
}

void Wire::set_pay_rate(double rate, double t) {
  L0_ = MotionProfile::move(t, L0_.position(t), rate, rate, MotionProfile::kInfinity, std::nullopt);
  rate_ = rate;
  changed();
}

void Wire::set_length_profile(const MotionProfile& profile) {
  L0_ = profile;
  changed();
}

double Wire::reeving_efficiency() const {
  const double eta = p_.sheave_efficiency;
  const int n = p_.parts;
  if (eta >= 1.0) return 1.0;
  return (1.0 - std::pow(eta, n)) / (n * (1.0 - eta));
}

double Wire::measure_length(const World& w) const {
  return (w.point_position(b_, pb_) - w.point_position(a_, pa_)).norm();
}

void Wire::do_apply(const World& w, double t, ForceAccumulator& acc) {
  const Vec3 xa = w.point_position(a_, pa_), xb = w.point_position(b_, pb_);
  const Vec3 d = xb - xa;
  const double l = d.norm();
  const Vec3 e = l > 1e-12 ? Vec3(d / l) : Vec3::Zero();
  const double ldot = e.dot(w.point_velocity(b_, pb_) - w.point_velocity(a_, pa_));
  const double L0 = std::max(unstretched_length(t), 1e-9);
  const double eps = (l - L0) / L0;
  rate_ = L0_.rate(t);
  const double eps_dot = ldot / L0 - l * rate_ / (L0 * L0);
  double tension = p_.EA * eps + p_.damping * p_.EA * eps_dot;
  length_ = l;
  length_rate_ = ldot;
  elongation_ = l - L0;
  slack_ = (l <= L0);
  if (p_.type == Type::wire && tension < 0.0) tension = 0.0;
  if (p_.type == Type::wire && slack_) tension = 0.0;
  tension_ = tension;
  if (tension == 0.0) return;
  const Vec3 F = (p_.parts * tension) * e;  // pulls a towards b
  acc.add_force_at_world_point(a_, F, xa);
  acc.add_force_at_world_point(b_, -F, xb);
}

double Wire::do_potential_energy(const World& w, double t) const {
  const double l = measure_length(w);
  const double L0 = unstretched_length(t);
  const double e = l - L0;
  if (p_.type == Type::wire && e <= 0.0) return 0.0;
  return 0.5 * p_.parts * p_.EA / L0 * e * e;
}

JointLimits::JointLimits(double stiffness, double damping, std::string name)
    : ForceElement(std::move(name)), k_(stiffness), c_(damping) {
  if (!(stiffness > 0.0) || !(damping >= 0.0))
    throw std::invalid_argument("joint limits '" + this->name() + "': stiffness must be > 0 and damping >= 0");
}

namespace {
// Penetration beyond the nearer limit (signed, 0 inside the range).
double penetration(const Model& m, int i, double q) {
  if (q > m.upper_limit(i)) return q - m.upper_limit(i);
  if (q < m.lower_limit(i)) return q - m.lower_limit(i);
  return 0.0;
}
bool limited(const Model& m, int i) {
  const JointType t = m.joint_type(i);
  return (t == JointType::revolute || t == JointType::prismatic) &&
         (std::isfinite(m.lower_limit(i)) || std::isfinite(m.upper_limit(i)));
}
}  // namespace

void JointLimits::do_apply(const World& w, double, ForceAccumulator& acc) {
  for (int k = 0; k < w.num_multibodies(); ++k) {
    const Model& m = w.model(k);
    for (int i = 0; i < m.num_bodies(); ++i) {
      if (!limited(m, i)) continue;
      const double e = penetration(m, i, w.joint_position(k, i));
      if (e != 0.0) acc.add_joint_force(k, i, 0, -k_ * e - c_ * w.joint_velocity(k, i));
    }
  }
}

double JointLimits::do_potential_energy(const World& w, double) const {
  double V = 0.0;
  for (int k = 0; k < w.num_multibodies(); ++k) {
    const Model& m = w.model(k);
    for (int i = 0; i < m.num_bodies(); ++i)
      if (limited(m, i)) {
        const double e = penetration(m, i, w.joint_position(k, i));
        V += 0.5 * k_ * e * e;
      }
  }
  return V;
}

}  // namespace scn::mbd
