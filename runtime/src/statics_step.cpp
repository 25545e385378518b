#include "scn/runtime/statics_step.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scn/plugin/registry.hpp"

namespace scn::runtime {

StaticsReport solve_initial_statics(mbd::World& world, mbd::VecX& x0,
                                    const std::vector<std::pair<int, int>>& held_joints, double gravity) {
  StaticsReport rep;
  rep.solved = true;
  solve::StaticsOptions o;
  o.gravity = gravity;
  rep.result = solve::solve_statics(world, x0, solve::held_mask(world, held_joints), o);
  // The world is evaluated at the result: every contact module reports its load there.
  for (int k = 0; k < world.num_forces(); ++k) {
    auto load = plugin::observable(world.force(k), "contact_force");
    if (!load) load = plugin::observable(world.force(k), "load");  // the support modules
    if (load) rep.contacts.push_back({world.force(k).name(), *load});
  }
  if (!rep.result.converged) {
    const std::string msg = "statics: " + rep.result.message + "; the dynamics were not started";
    world.update(0.0, x0);
    throw StaticsError(msg, std::move(rep));
  }
  x0.head(world.nq()) = rep.result.x.head(world.nq());  // velocities stay as init gives them
  return rep;
}

std::string statics_json(const StaticsReport& rep, int indent, bool with_time) {
  nlohmann::ordered_json j;
  if (!rep.solved) {
    j["skipped"] = true;
    return j.dump(indent);
  }
  const solve::StaticsResult& r = rep.result;
  j["converged"] = r.converged;
  if (!r.converged) j["message"] = r.message;
  j["residual"] = r.residual;
  j["residual_at"] = r.residual_at;
  j["iterations"] = r.iterations;
  j["method"] = r.method;
  if (rep.still_water) j["still_water"] = true;
  if (with_time) j["seconds"] = r.seconds;
  j["unconstrained"] = r.unconstrained;
  j["wires"] = nlohmann::ordered_json::array();
  for (const auto& w : r.wires)
    j["wires"].push_back({{"name", w.name}, {"tension", w.tension}, {"strain", w.strain}, {"slack", w.slack}});
  j["contacts"] = nlohmann::ordered_json::array();
  for (const auto& c : rep.contacts) j["contacts"].push_back({{"name", c.name}, {"load", c.load}});
  return j.dump(indent);
}

std::string statics_text(const StaticsReport& rep) {
  if (!rep.solved) return "statics: off (init { statics = off })\n";
  const solve::StaticsResult& r = rep.result;
  std::ostringstream os;
  char buf[256];
  if (r.residual_at.empty()) {
    std::snprintf(buf, sizeof buf, "statics: nothing free (every coordinate is held by an action), %.3f ms\n", 1e3 * r.seconds);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "statics: %s by %s in %d iterations, %.3f ms; max residual %.3g at %s\n",
                r.converged ? "balanced" : "NOT balanced", r.method.c_str(), r.iterations, 1e3 * r.seconds, r.residual,
                r.residual_at.empty() ? "-" : r.residual_at.c_str());
  os << buf;
  if (rep.still_water) os << "  in still water: the waves are left out of the equilibrium\n";
  if (!r.converged) os << "  " << r.message << "\n";
  for (const auto& w : r.wires) {
    std::snprintf(buf, sizeof buf, "  wire %-12s tension %12.6g kN  strain %.4g %%%s\n", w.name.c_str(), w.tension / 1e3,
                  100 * w.strain, w.slack ? "  (slack)" : "");
    os << buf;
  }
  for (const auto& c : rep.contacts) {
    std::snprintf(buf, sizeof buf, "  contact %-9s load %12.6g kN\n", c.name.c_str(), c.load / 1e3);
    os << buf;
  }
  if (!r.unconstrained.empty()) {
    os << "  free directions nothing holds:";
    for (const auto& u : r.unconstrained) os << " " << u;
    os << "\n";
  }
  return os.str();
}

}  // namespace scn::runtime
