#include <scn/solve/integrator.hpp>

#include <scn/mbd/world.hpp>

#include <cmath>
#include <sstream>

namespace scn::solve {

// ---- WorldSystem ----
int WorldSystem::nq() const { return world_.nq(); }
int WorldSystem::nv() const { return world_.nv(); }
int WorldSystem::nz() const { return world_.nz(); }
void WorldSystem::accept_step(double t, ConstVecRef x) { world_.accept_step(t, x); }
void WorldSystem::rhs(double t, ConstVecRef x, VecRef xdot) { world_.rhs(t, x, xdot); }
void WorldSystem::project(VecRef x) const { world_.normalize(x); }
void WorldSystem::integrate_configuration(ConstVecRef q, ConstVecRef dv, VecRef q_out) const {
  world_.integrate_configuration(q, dv, q_out);
}
void WorldSystem::mass_matrix(ConstVecRef q, Eigen::Ref<MatX> M) { world_.mass_matrix(q, M); }
void WorldSystem::generalized_forces(double t, ConstVecRef q, ConstVecRef v, VecRef F) {
  world_.generalized_forces(t, q, v, F);
}

// ---- Integrator ----
Integrator::Integrator(std::string name, DynamicSystem& sys, const IntegratorOptions& opt)
    : sys_(sys), opt_(opt), x_(VecX::Zero(sys.nx())), name_(std::move(name)) {}

void Integrator::reset(double t, ConstVecRef x) {
  if (x.size() != sys_.nx())
    throw IntegratorError(name_ + ": state has " + std::to_string(x.size()) + " entries, the system " +
                          std::to_string(sys_.nx()));
  t_ = t;
  x_ = x;
  sys_.project(x_);
  ++stats_.restarts;
  started_ = true;
  do_reset();
}

void Integrator::set_events(std::vector<StateEvent> events) {
  for (const auto& e : events)
    if (!e.g) throw IntegratorError(name_ + ": event '" + e.name + "' has no function");
  events_ = std::move(events);
  if (started_) do_events_changed();
}

AdvanceResult Integrator::advance(double t_out) {
  if (!started_) throw IntegratorError(name_ + ": call reset(t, x) before advance");
  if (!(t_out >= t_)) {
    std::ostringstream s;
    s << name_ << ": cannot advance backwards from t = " << t_ << " to " << t_out;
    throw IntegratorError(s.str());
  }
  if (t_out == t_) return {t_, -1, {}};
  return do_advance(t_out);
}

void Integrator::dense_output(double t, VecRef x) {
  if (x.size() != sys_.nx()) throw IntegratorError(name_ + ": dense output needs a state of size nx");
  do_dense_output(t, x);
}

IntegratorOptions parse_options(const std::map<std::string, double>& values) {
  IntegratorOptions o;
  static const char* kValid = "step, rtol, atol, max_step, alpha, event_tol, newton_tol, max_newton";
  for (const auto& [key, value] : values) {
    if (key == "step") o.step = value;
    else if (key == "rtol") o.rtol = value;
    else if (key == "atol") o.atol = value;
    else if (key == "max_step") o.max_step = value;
    else if (key == "alpha") o.alpha = value;
    else if (key == "event_tol") o.event_tol = value;
    else if (key == "newton_tol") o.newton_tol = value;
    else if (key == "max_newton") o.max_newton = static_cast<int>(value);
    else throw IntegratorError("unknown integrator parameter '" + key + "'; valid: " + kValid);
  }
  return o;
}

}  // namespace scn::solve
