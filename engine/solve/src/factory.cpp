#include "fixed_step.hpp"
#include "sundials.hpp"

#include <cmath>
#include <sstream>

namespace scn::solve {

const std::vector<std::string>& integrator_names() {
  static const std::vector<std::string> names = {"euler", "semi_implicit_euler", "rk4", "ab2", "ab3", "ab4",
                                                 "hht", "cvode_bdf", "cvode_adams", "arkode_erk",
                                                 "arkode_dirk"};
  return names;
}

namespace {
[[noreturn]] void bad(std::string_view name, const std::string& what) {
  throw IntegratorError("integrator '" + std::string(name) + "': " + what);
}
bool fixed_step(std::string_view n) {
  return n == "euler" || n == "semi_implicit_euler" || n == "rk4" || n == "ab2" || n == "ab3" || n == "ab4" ||
         n == "hht";
}
}  // namespace

std::unique_ptr<Integrator> make_integrator(std::string_view name, DynamicSystem& sys, const IntegratorOptions& o) {
  const auto& names = integrator_names();
  bool known = false;
  for (const auto& n : names) known = known || n == name;
  if (!known) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw IntegratorError("unknown integrator '" + std::string(name) + "'; valid: " + list);
  }
  if (fixed_step(name) && !(o.step > 0.0 && std::isfinite(o.step))) bad(name, "step must be > 0 (s)");
  if (!(o.event_tol > 0.0)) bad(name, "event_tol must be > 0 (s)");
  if (name == "hht") {
    if (!(o.alpha >= -1.0 / 3.0 && o.alpha <= 0.0)) {
      std::ostringstream s;
      s << "alpha must be in [-1/3, 0], got " << o.alpha;
      bad(name, s.str());
    }
    if (!(o.newton_tol > 0.0) || o.max_newton < 1) bad(name, "newton_tol must be > 0 and max_newton >= 1");
  }
  if (!fixed_step(name)) {
    if (!(o.rtol > 0.0) || !(o.atol > 0.0)) bad(name, "rtol and atol must be > 0");
    if (!(o.max_step >= 0.0)) bad(name, "max_step must be >= 0 (0: unlimited)");
  }
  using namespace detail;
  std::unique_ptr<Integrator> out;
  if (name == "euler") out = std::make_unique<ExplicitEuler>(sys, o);
  else if (name == "semi_implicit_euler") out = std::make_unique<SemiImplicitEuler>(sys, o);
  else if (name == "rk4") out = std::make_unique<RungeKutta4>(sys, o);
  else if (name == "ab2") out = std::make_unique<AdamsBashforth>(2, sys, o);
  else if (name == "ab3") out = std::make_unique<AdamsBashforth>(3, sys, o);
  else if (name == "ab4") out = std::make_unique<AdamsBashforth>(4, sys, o);
  else if (name == "hht") out = std::make_unique<Hht>(sys, o);
  else if (name == "cvode_bdf") out = std::make_unique<SundialsIntegrator>("cvode_bdf", SundialsIntegrator::Kind::cvode_bdf, sys, o);
  else if (name == "cvode_adams") out = std::make_unique<SundialsIntegrator>("cvode_adams", SundialsIntegrator::Kind::cvode_adams, sys, o);
  else if (name == "arkode_erk") out = std::make_unique<SundialsIntegrator>("arkode_erk", SundialsIntegrator::Kind::arkode_erk, sys, o);
  else out = std::make_unique<SundialsIntegrator>("arkode_dirk", SundialsIntegrator::Kind::arkode_dirk, sys, o);
  return out;
}

}  // namespace scn::solve
