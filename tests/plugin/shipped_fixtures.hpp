#pragma once
// The shipped actor kinds and force modules (static builds of the same sources, no dlopen)
// and the small pieces the physics tests build their worlds and settings from.
#include <memory>
#include <string>

#include <scn/plugin/export.hpp>
#include <scn/plugin/registry.hpp>
#include <scn/solve/integrator.hpp>
#include <scn/solve/system.hpp>

#include "scn_test/settings.hpp"
#include "test_support.hpp"

SCN_PLUGIN_DECLARE_STATIC(scn_actors);
SCN_PLUGIN_DECLARE_STATIC(scn_forces);

namespace scn::test {

/// Standard gravity, no sea, still air: outlives every element the tests create.
inline const plugin::Environment kEnvironment{};
inline constexpr double g0 = 9.80665;  // standard gravity, the environment's default

inline plugin::Registry& registry() {
  static plugin::Registry r = [] {
    plugin::Registry reg;
    reg.add_static("scn_actors", SCN_PLUGIN_STATIC_ENTRY(scn_actors));
    reg.add_static("scn_forces", SCN_PLUGIN_STATIC_ENTRY(scn_forces));
    return reg;
  }();
  return r;
}

/// A force module of the shipped plug-ins, created and added to the world.
inline void add(mbd::World& w, const std::string& module, const std::string& name, const plugin::Target& t,
                const plugin::Settings& s) {
  w.add_force(registry().create_force(module, w, name, t, s, kEnvironment));
}

/// A 1 m, 10 kg pendulum on a revolute joint about y (θ = 0 horizontal, π/2 hanging).
inline mbd::MultibodySpec pendulum() {
  return one_body("p", mbd::JointType::revolute, mbd::Vec3::UnitY(), 10.0, mbd::Vec3(1.0, 0.0, 0.0), {0.1, 0.5, 0.5});
}

/// Integrates to t_end with RK4 (step h) and returns the state.
inline Eigen::VectorXd settle(mbd::World& w, Eigen::VectorXd x, double t_end, double h = 1e-3) {
  solve::WorldSystem sys(w);
  solve::IntegratorOptions o;
  o.step = h;
  auto integ = solve::make_integrator("rk4", sys, o);
  integ->reset(0.0, x);
  integ->advance(t_end);
  return integ->state();
}

/// Drives a behaviour like the Actor model does: act() after each step, then check().
struct Driver {
  mbd::World& w;
  solve::WorldSystem sys;
  std::unique_ptr<solve::Integrator> integ;
  TestContext c;
  int seen = 0;
  Driver(mbd::World& world, const Eigen::VectorXd& x0) : w(world), sys(world), c(world) {
    solve::IntegratorOptions o;
    o.step = 1e-3;
    integ = solve::make_integrator("rk4", sys, o);
    integ->reset(0.0, x0);
    w.update(0.0, x0);
  }
  void sync() {
    if (c.discontinuities != seen) {
      seen = c.discontinuities;
      integ->notify_discontinuity();
    }
  }
  /// Steps of dt until check() or t_end; returns the time it ended.
  double run(plugin::ActorBehaviour& b, double dt, double t_end, bool stop_on_check = true) {
    b.begin(c);
    sync();
    while (c.t < t_end - 1e-12) {
      integ->advance(c.t + dt);
      c.t = integ->time();
      w.update(c.t, integ->state());
      b.act(c, dt);
      sync();
      if (stop_on_check && b.check(c)) break;
    }
    b.end(c, false);
    sync();
    return c.t;
  }
};

}  // namespace scn::test
