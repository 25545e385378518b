// State events across integrators, integrator selection errors, restarts on discontinuities.
#include <gtest/gtest.h>

#include <cmath>

#include <scn/solve/events.hpp>

#include "solve_support.hpp"

using namespace scn;
using namespace scn::test;
using Eigen::VectorXd;

namespace {
double time_to_reach(const std::string& method, double h, double angle) {
  WorldFixture f(pendulum_spec(1.0, 0.5, 1.0 / 12.0, 1e-3));
  auto integ = make(method, *f.sys, h, -0.05);
  integ->reset(0.0, f.world.initial_state());
  integ->set_events({{"J1 reaches angle", [angle](double, solve::ConstVecRef x) { return x(0) - angle; },
                      solve::Direction::rising}});
  const auto r = integ->advance(5.0);
  EXPECT_TRUE(r.event_fired()) << method;
  EXPECT_EQ(r.event, 0);
  EXPECT_NEAR(integ->state()(0), angle, 1e-6) << method;
  return r.t;
}
}  // namespace

TEST(Events, PendulumReachesAngleAtTheSameTimeAcrossIntegrators) {
  const double angle = 75.0 * M_PI / 180.0;
  const double t_ref = time_to_reach("cvode_bdf", 1e-3, angle);
  EXPECT_GT(t_ref, 0.1);
  struct Case {
    const char* method;
    double h;
  };
  for (const Case c : {Case{"rk4", 1e-3}, Case{"hht", 1e-4}, Case{"ab4", 1e-3}, Case{"cvode_adams", 1e-3},
                       Case{"arkode_erk", 1e-3}, Case{"arkode_dirk", 1e-3}}) {
    EXPECT_NEAR(time_to_reach(c.method, c.h, angle), t_ref, 1e-6) << c.method;
  }
}

TEST(Events, ReportsWhichFunctionFiredAndHonoursDirection) {
  for (const char* method : {"rk4", "cvode_bdf"}) {
    WorldFixture f(pendulum_spec(1.0, 0.5, 1.0 / 12.0, 1e-3));
    auto integ = make(method, *f.sys, 1e-3);
    integ->reset(0.0, f.world.initial_state());
    const double a150 = 150.0 * M_PI / 180.0, a75 = 75.0 * M_PI / 180.0;
    integ->set_events({
        {"150", [a150](double, solve::ConstVecRef x) { return x(0) - a150; }, solve::Direction::rising},
        {"75 falling", [a75](double, solve::ConstVecRef x) { return x(0) - a75; }, solve::Direction::falling},
        {"75", [a75](double, solve::ConstVecRef x) { return x(0) - a75; }, solve::Direction::rising},
    });
    auto r = integ->advance(10.0);
    EXPECT_EQ(r.event, 2) << method;
    const double t75 = r.t;
    r = integ->advance(10.0);
    EXPECT_EQ(r.event, 0) << method;
    r = integ->advance(10.0);  // swinging back: the falling 75° event
    EXPECT_EQ(r.event, 1) << method;
    EXPECT_GT(r.t, t75);
  }
}

TEST(Integrators, BadNameListsTheValidOnes) {
  WorldFixture f(chain_spec(2));
  try {
    solve::make_integrator("rk5", *f.sys);
    FAIL() << "no error";
  } catch (const solve::IntegratorError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rk5"), std::string::npos);
    for (const auto& n : solve::integrator_names()) EXPECT_NE(m.find(n), std::string::npos) << n;
  }
}

TEST(Integrators, BadValuesAreClearErrors) {
  WorldFixture f(chain_spec(2));
  solve::IntegratorOptions o;
  o.alpha = -0.5;
  try {
    solve::make_integrator("hht", *f.sys, o);
    FAIL() << "no error";
  } catch (const solve::IntegratorError& e) {
    EXPECT_NE(std::string(e.what()).find("[-1/3, 0]"), std::string::npos) << e.what();
  }
  o = {};
  o.step = 0.0;
  EXPECT_THROW(solve::make_integrator("rk4", *f.sys, o), solve::IntegratorError);
  o = {};
  o.rtol = -1.0;
  EXPECT_THROW(solve::make_integrator("cvode_bdf", *f.sys, o), solve::IntegratorError);
  EXPECT_THROW(solve::parse_options({{"stpe", 1e-3}}), solve::IntegratorError);
  EXPECT_EQ(solve::parse_options({{"step", 2e-3}, {"alpha", -0.1}}).step, 2e-3);
  auto integ = solve::make_integrator("rk4", *f.sys);
  EXPECT_THROW(integ->advance(1.0), solve::IntegratorError);  // not reset
}

namespace {
MultibodySpec slider_spec() {
  MultibodySpec s;
  s.name = "slider";
  BodySpec b;
  b.name = "car";
  b.mass = 3.0;
  b.inertia = Mat3::Identity();
  s.bodies.push_back(b);
  JointSpec j;
  j.name = "P";
  j.type = JointType::prismatic;
  j.parent = "world";
  j.child = "car";
  j.axis = Vec3::UnitZ();
  s.joints.push_back(j);
  return s;
}
}  // namespace

TEST(Integrators, RestartAfterForceSwitchedOn) {
  // Gravity off until t = 0.5 s, then on: z(t) = −g (t − 0.5)²/2. Multistep history from before
  // the switch, or stale accelerations in HHT, would spoil this exactly representable motion.
  for (const char* method : {"ab2", "ab3", "ab4", "rk4", "hht", "cvode_bdf", "arkode_erk"}) {
    WorldFixture f(slider_spec());
    auto& g = f.world.force("gravity");
    g.set_enabled(false);
    auto integ = make(method, *f.sys, 1e-2);
    integ->reset(0.0, f.world.initial_state());
    integ->advance(0.5);
    g.set_enabled(true);
    integ->notify_discontinuity();
    integ->advance(1.0);
    const double tol = std::string(method).rfind("cvode", 0) == 0 || std::string(method).rfind("arkode", 0) == 0
                           ? 1e-7 : 1e-11;
    EXPECT_NEAR(integ->state()(0), -9.80665 * 0.125, tol) << method;
    EXPECT_NEAR(integ->time(), 1.0, 1e-14) << method;
  }
}

TEST(JointLimits, PenaltyStopHoldsTheUpperLimit) {
  MultibodySpec s = pendulum_spec(1.0, 0.5, 1.0 / 12.0, 1e-3);
  s.joints[0].upper = M_PI / 4;
  WorldFixture f(s);
  const double k = 1e4;
  f.world.add_force(std::make_unique<JointLimits>(k, 0.0));
  auto integ = make("rk4", *f.sys, 1e-4);
  integ->reset(0.0, f.world.initial_state());
  double worst = 0.0;
  for (int n = 1; n <= 20000; ++n) {
    integ->advance(n * 1e-4);
    worst = std::max(worst, integ->state()(0));
  }
  // Energy bound on the penetration: ½kδ² ≤ m g d (the whole drop from horizontal).
  EXPECT_GT(worst, M_PI / 4);
  EXPECT_LT(worst, M_PI / 4 + std::sqrt(2 * 1.0 * 9.80665 * 0.5 / k));
}

TEST(Events, WireLengthReachesTargetWhileHaulingIn) {
  MultibodySpec s;
  s.name = "block";
  BodySpec b;
  b.name = "block";
  b.mass = 2000.0;
  b.inertia = Vec3(800.0, 900.0, 1000.0).asDiagonal();
  s.bodies.push_back(b);
  JointSpec j;
  j.name = "float";
  j.type = JointType::free;
  j.parent = "world";
  j.child = "block";
  s.joints.push_back(j);
  WorldFixture f(s);
  Wire::Params p;
  p.EA = 1e7;
  p.parts = 4;
  p.L0 = 10.0;
  p.damping = 0.02;
  auto& w = f.world.add_force(std::make_unique<Wire>("W1", f.world, BodyRef::ground(), Vec3(0, 0, 20),
                                                     f.world.body("block", "block"), Vec3::Zero(), p));
  const double eps = 2000.0 * 9.80665 / (4 * 1e7);
  VectorXd x = f.world.initial_state();
  x(2) = 20.0 - 10.0 * (1 + eps);
  w.set_pay_rate(-0.1, 0.0);
  for (const char* method : {"rk4", "cvode_bdf"}) {
    auto integ = make(method, *f.sys, 1e-3);
    integ->reset(0.0, x);
    integ->set_events({solve::wire_length_reaches(f.world, w, 9.5, solve::Direction::falling)});
    const auto r = integ->advance(20.0);
    ASSERT_TRUE(r.event_fired()) << method;
    // Steady hauling: l(t) = (L0 + rate·t)(1 + ε).
    EXPECT_NEAR(r.t, (10.0 - 9.5 / (1 + eps)) / 0.1, 1e-5) << method;
  }
}

TEST(Events, JointHelpersIndexTheState) {
  WorldFixture f(chain_spec(3));
  VectorXd x = f.world.initial_state();
  x(1) = 0.25;
  x(f.world.nq() + 2) = -1.5;
  const auto e1 = solve::joint_position_reaches(f.world, 0, 1, 0.2);
  const auto e2 = solve::joint_velocity_reaches(f.world, 0, 2, -1.0);
  EXPECT_NEAR(e1.g(0.0, x), 0.05, 1e-15);
  EXPECT_NEAR(e2.g(0.0, x), -0.5, 1e-15);
  EXPECT_THROW(solve::joint_position_reaches(f.world, 0, 7, 0.0), std::invalid_argument);
  f.world.update(0.0, x);
  EXPECT_EQ(f.world.joint_position(0, 1), 0.25);
  EXPECT_EQ(f.world.joint_velocity(0, 2), -1.5);
}

TEST(World, JointDampingAndInputsEnterAsGeneralizedForces) {
  MultibodySpec s = chain_spec(3);
  s.joints[1].damping = 2.5;
  WorldFixture f(s, false);
  VectorXd x = f.world.initial_state();
  x.head(3) << 0.1, -0.4, 0.7;
  x.tail(3) << 0.3, 1.2, -0.8;
  f.world.set_joint_input(0, 2, 0, 4.0);
  VectorXd qdd(3);
  f.world.accelerations(0.0, x, qdd);
  Data d(f.world.model(0));
  VectorXd tau(3);
  tau << 0.0, -2.5 * 1.2, 4.0;
  aba(f.world.model(0), d, x.head(3), x.tail(3), tau);
  EXPECT_LT((qdd - d.qdd).norm(), 1e-12);
  // Second-order view: M q̈ + F = 0.
  Eigen::MatrixXd M(3, 3);
  VectorXd F(3);
  f.world.mass_matrix(x.head(3), M);
  f.world.generalized_forces(0.0, x.head(3), x.tail(3), F);
  EXPECT_LT((M * qdd + F).norm(), 1e-10);
}
