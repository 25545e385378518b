// The run's divergence watch (Host members): after every accepted step, before it is
// recorded, the state must be finite and within physical bounds (positions, speeds, wire
// tensions, the energy without a source); a step outside them stops the run as diverged,
// with the likely cause.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "host.hpp"
#include "scn/io/files.hpp"

namespace scn::runtime {

using io::format_number;

std::string Host::likely_cause(double t) const {
  const mbd::World& w = plant_.world;
  // The stiffest wire against the step: a period under ~10 steps is the usual cause.
  std::ostringstream os;
  os << "the step (" << format_number(spec_.integrator.options.step)
     << " s) may be too large for the model's stiffest element (a contact, a support or a wire): reduce the step or "
        "use an implicit integrator (hht_alpha, cvode)";
  std::string cause = os.str();
  double m_min = 1e300;
  for (int mb = 0; mb < w.num_multibodies(); ++mb)
    for (int i = 0; i < w.model(mb).num_bodies(); ++i)
      if (w.model(mb).joint_nv(i) > 0) m_min = std::min(m_min, w.model(mb).mass(i));
  double worst = 1e300;
  for (const auto& [name, wire] : plant_.wires) {
    const double k = wire->params().parts * wire->params().EA / std::max(1e-9, wire->unstretched_length(t));
    const double period = 2 * M_PI * std::sqrt(m_min / k);
    if (period < worst && period < 10 * spec_.integrator.options.step) {
      worst = period;
      std::ostringstream ws;
      ws << "wire '" << name << "' (hook stiffness " << format_number(k) << " N/m) has a natural period of about "
         << format_number(period) << " s against a step of " << format_number(spec_.integrator.options.step)
         << " s: reduce the step or use an implicit integrator (hht_alpha, cvode)";
      cause = ws.str();
    }
  }
  return cause;
}

void Host::check_finite(double t) const {
  const mbd::VecX& x = integrator_->state();
  if (x.allFinite()) return;
  const mbd::World& w = plant_.world;
  int bad = 0;
  while (bad < x.size() && std::isfinite(x[bad])) ++bad;
  std::string culprit = "coordinate " + std::to_string(bad);
  for (int mb = 0; mb < w.num_multibodies(); ++mb) {
    const mbd::Model& m = w.model(mb);
    for (int j = 0; j < m.num_bodies(); ++j) {
      const int q0 = w.q_offset(mb) + m.idx_q(j);
      const int v0 = w.nq() + w.v_offset(mb) + m.idx_v(j);
      if ((bad >= q0 && bad < q0 + m.joint_nq(j)) || (bad >= v0 && bad < v0 + m.joint_nv(j)))
        culprit = "joint '" + m.joint_name(j) + "' of multibody '" + m.name() + "' (body '" + m.body_name(j) + "')";
    }
  }
  std::string kept;
  if (divergence_) kept = "; the results are kept up to t = " + format_number(divergence_->last_good) + " s, the last step within bounds";
  throw RunError("t = " + format_number(t) + " s: the state became NaN or infinite at " + culprit + kept +
                 "; likely cause: " + likely_cause(t));
}

void Host::init_bounds() {
  mbd::World& w = plant_.world;
  w.update(0.0, plant_.x0);
  Bounds& b = bounds_;
  double extent = 0, mass = 0;
  for (int mb = 0; mb < w.num_multibodies(); ++mb) {
    const mbd::Model& m = w.model(mb);
    for (int j = 0; j < m.num_bodies(); ++j) {
      const mbd::BodyRef r{mb, j};
      extent = std::max(extent, w.body_position(r).norm());
      if (std::find(plant_.fixed_bodies.begin(), plant_.fixed_bodies.end(), m.body_name(j)) != plant_.fixed_bodies.end())
        continue;
      b.bodies.push_back(r);
      b.names.push_back(m.body_name(j));
      mass += m.mass(j);
    }
  }
  const double g = plant_.environment.gravity;
  b.position = 10e3 + 10 * extent;  // 10 km beyond the model's extent: no yard, no mooring spread
  b.speed = 100.0;                  // m/s: a free fall of 500 m; cranes and vessels move at a few m/s
  b.rate = 20 * M_PI;               // rad/s: ten revolutions per second
  b.energy = mass * (g * 10.0 + 0.5 * 10.0 * 10.0);  // lifting everything 10 m and moving it at 10 m/s
  for (const auto& [name, wire] : plant_.wires) {
    double bound = g * mass > 0 ? 100 * g * mass : std::numeric_limits<double>::infinity();
    for (const CapacitySpec& c : spec_.capacities)
      if (c.kind == plugin::TargetKind::wire && c.entity == name && c.settings.values.has("MBL"))
        bound = std::min(bound, 10 * c.settings.values.number("MBL"));
    b.tension.push_back(bound);
  }
  b.energy_watched = !plant_.environment.sea.waves && !plant_.environment.air.wind;
  for (const ModuleSpec& m : spec_.modules)
    if (m.kind == "wind" || m.kind == "current") b.energy_watched = false;
}

void Host::diverged(double t0, double t1, const std::string& what) {
  divergence_ = Divergence{t1, t0, what};
  throw RunError("t = " + format_number(t1) + " s: the run diverged: " + what +
                 "; the results are kept up to t = " + format_number(t0) +
                 " s, the last step within bounds; likely cause: " + likely_cause(t1));
}

void Host::check_bounds(double t0, double t1) {
  if (!integrator_->state().allFinite()) {
    divergence_ = Divergence{t1, t0, "the state became NaN or infinite"};
    check_finite(t1);
  }
  const mbd::World& w = plant_.world;
  const Bounds& b = bounds_;
  auto num = [](double x) { return format_number(x); };
  for (std::size_t i = 0; i < b.bodies.size(); ++i) {
    const double r = w.body_position(b.bodies[i]).norm();
    if (r > b.position)
      diverged(t0, t1, "body '" + b.names[i] + "' is " + num(r) + " m from the origin, beyond the bound of " +
                           num(b.position) + " m (10 km beyond the model's extent)");
    const double v = w.point_velocity(b.bodies[i], mbd::Vec3::Zero()).norm();
    if (v > b.speed)
      diverged(t0, t1, "body '" + b.names[i] + "' moves at " + num(v) + " m/s, beyond the bound of " + num(b.speed) + " m/s");
    const mbd::Data& d = w.data(b.bodies[i].multibody);
    const double omega = d.v[static_cast<std::size_t>(b.bodies[i].body)].head<3>().norm();
    if (omega > b.rate)
      diverged(t0, t1, "body '" + b.names[i] + "' turns at " + num(omega) + " rad/s, beyond the bound of " + num(b.rate) +
                           " rad/s (ten revolutions per second)");
  }
  for (std::size_t i = 0; i < plant_.wires.size(); ++i) {
    const double T = plant_.wires[i].second->total_tension();
    if (T > b.tension[i])
      diverged(t0, t1, "wire '" + plant_.wires[i].first + "' carries " + num(T) + " N, beyond the bound of " +
                           num(b.tension[i]) + " N (10 x its MBL, or 100 x the weight of every moving body)");
  }
  // A running action supplies energy unless it is a collector (`normal`: it drives nothing).
  const bool driven =
      std::any_of(actions_.begin(), actions_.end(), [](const Action& a) { return a.armed && a.spec->kind != "normal"; });
  if (!b.energy_watched || driven) {
    energy_ref_set_ = false;
    return;
  }
  const double E = w.kinetic_energy() + w.potential_energy();
  if (!energy_ref_set_) {
    energy_ref_ = E;
    energy_ref_t_ = t1;
    energy_ref_set_ = true;
  } else if (E - energy_ref_ > b.energy) {
    diverged(t0, t1, "the mechanical energy grew by " + num(E - energy_ref_) + " J since t = " + num(energy_ref_t_) +
                         " s with no drive, wave or wind to supply it, beyond the bound of " + num(b.energy) +
                         " J (lifting every moving body 10 m and moving it at 10 m/s)");
  }
}

}  // namespace scn::runtime
