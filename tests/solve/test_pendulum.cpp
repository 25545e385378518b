// Pendulum periods, energy drift, convergence order, momentum conservation.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdio>

#include "solve_support.hpp"

using namespace scn;
using namespace scn::test;
using Eigen::VectorXd;

namespace {

constexpr double kG = 9.80665;  // standard gravity, mbd::Gravity's default

// Period from two successive downward passes through the hanging position.
double measured_period(WorldFixture& f, const std::string& method, double h, double amplitude) {
  auto integ = make(method, *f.sys, h);
  VectorXd x = f.world.initial_state();
  x(0) = M_PI / 2 + amplitude;
  integ->reset(0.0, x);
  integ->set_events({{"hanging", [](double, solve::ConstVecRef s) { return s(0) - M_PI / 2; },
                      solve::Direction::falling}});
  const auto first = integ->advance(10.0);
  EXPECT_TRUE(first.event_fired());
  const auto second = integ->advance(10.0);
  EXPECT_TRUE(second.event_fired());
  return second.t - first.t;
}

}  // namespace

TEST(Pendulum, SimplePeriod) {
  const double L = 1.0;
  WorldFixture f(pendulum_spec(1.0, L, 1e-9, 1e-9));
  const double T = 2 * M_PI * std::sqrt(L / kG);
  for (const char* method : {"rk4", "cvode_bdf"}) {
    const double Tm = measured_period(f, method, 1e-3, 0.01);
    EXPECT_NEAR(Tm / T, 1.0, 1e-4) << method;
  }
}

TEST(Pendulum, CompoundPeriod) {
  const double m = 1.0, d = 0.5, Icm = 1.0 / 12.0;
  WorldFixture f(pendulum_spec(m, d, Icm, 1e-3));
  const double T = 2 * M_PI * std::sqrt((Icm + m * d * d) / (m * kG * d));
  EXPECT_NEAR(measured_period(f, "rk4", 1e-3, 0.01) / T, 1.0, 1e-4);
}

namespace {
struct Drift {
  double max_first_half = 0.0, max_second_half = 0.0, final_change = 0.0;
};

Drift energy_drift(const std::string& method, double h, double t_end) {
  WorldFixture f(chain_spec(2));
  auto integ = make(method, *f.sys, h, -0.1);
  VectorXd x = f.world.initial_state();  // released horizontal at rest
  integ->reset(0.0, x);
  const double E0 = f.energy(0.0, x);
  Drift d;
  const long n = std::lround(t_end / h);
  for (long k = 1; k <= n; ++k) {
    const double t = k * h;
    integ->advance(t);
    if (k % 10 != 0) continue;  // sample the energy every 10 ms
    d.final_change = f.energy(t, integ->state()) - E0;
    double& worst = t <= 0.5 * t_end ? d.max_first_half : d.max_second_half;
    worst = std::max(worst, std::abs(d.final_change));
  }
  return d;
}
}  // namespace

TEST(DoublePendulum, EnergyDriftOverTwentySeconds) {
  const double drop = 2.0 * kG;  // potential drop from horizontal to hanging: m g (0.5 + 1.5) m (J)
  std::printf("\n  energy drift, double pendulum released horizontal, 20 s, h = 1 ms\n");
  std::printf("  %-20s %14s %14s %14s\n", "method", "max|dE| 0-10s", "max|dE| 10-20s", "E(20)-E0 (J)");
  std::map<std::string, Drift> drift;
  for (const char* method : {"euler", "semi_implicit_euler", "rk4", "ab2", "ab3", "ab4", "hht"}) {
    const Drift d = energy_drift(method, 1e-3, 20.0);
    std::printf("  %-20s %14.3e %14.3e %14.3e\n", method, d.max_first_half, d.max_second_half, d.final_change);
    drift[method] = d;
  }
  auto worst = [&](const char* m) { return std::max(drift[m].max_first_half, drift[m].max_second_half); };
  // RK4 keeps the energy to about 1.5e-7 J (REFERENCES.md).
  EXPECT_LT(worst("rk4"), 1e-6 * drop);
  // Explicit Euler feeds energy in: the error grows, and it is the largest of all.
  EXPECT_GT(drift["euler"].final_change, 0.0);
  EXPECT_GT(drift["euler"].max_second_half, drift["euler"].max_first_half);
  for (const char* m : {"semi_implicit_euler", "rk4", "ab2", "ab3", "ab4", "hht"}) EXPECT_LT(worst(m), worst("euler")) << m;
  // Adams–Bashforth: each order better than the one below at the same step.
  EXPECT_LT(worst("ab3"), worst("ab2"));
  EXPECT_LT(worst("ab4"), worst("ab3"));
  // HHT-α: second order with numerical dissipation, no growth.
  EXPECT_LT(worst("hht"), 1e-2);
  // Symplectic Euler: an error of first order — halving the step halves it over a horizon
  // where the trajectories stay close.
  const Drift coarse = energy_drift("semi_implicit_euler", 1e-3, 4.0), fine = energy_drift("semi_implicit_euler", 5e-4, 4.0);
  const double ratio = std::max(coarse.max_first_half, coarse.max_second_half) /
                       std::max(fine.max_first_half, fine.max_second_half);
  EXPECT_GT(ratio, 1.6);
  EXPECT_LT(ratio, 2.5);
}

namespace {
// Error at t = 1 s of the configuration of the double pendulum against a fine RK4 solution.
double error_at_one_second(const std::string& method, double h, const VectorXd& ref) {
  WorldFixture f(chain_spec(2));
  auto integ = make(method, *f.sys, h, -0.1);
  integ->reset(0.0, f.world.initial_state());
  integ->advance(1.0);
  return (integ->state().head(2) - ref.head(2)).lpNorm<Eigen::Infinity>();
}
}  // namespace

TEST(DoublePendulum, ConvergenceOrders) {
  WorldFixture f(chain_spec(2));
  auto fine = make("rk4", *f.sys, 1e-4);
  fine->reset(0.0, f.world.initial_state());
  fine->advance(1.0);
  const VectorXd ref = fine->state();
  struct Case {
    const char* method;
    double h;
    double order;
  };
  const Case cases[] = {{"euler", 1e-3, 1}, {"semi_implicit_euler", 1e-3, 1}, {"rk4", 1e-2, 4}, {"ab2", 4e-3, 2},
                        {"ab3", 4e-3, 3},   {"ab4", 4e-3, 4},               {"hht", 4e-3, 2}};
  std::printf("\n  measured order as h halves (double pendulum, error of q at t = 1 s)\n");
  for (const auto& c : cases) {
    const double e1 = error_at_one_second(c.method, c.h, ref);
    const double e2 = error_at_one_second(c.method, c.h / 2, ref);
    const double e3 = error_at_one_second(c.method, c.h / 4, ref);
    const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
    std::printf("  %-20s h = %.4g: errors %.3e %.3e %.3e, orders %.3f %.3f\n", c.method, c.h, e1, e2, e3, p1, p2);
    EXPECT_NEAR(p2, c.order, 0.25) << c.method;
  }
}

TEST(FreeBody, KeepsMomentumWithoutGravity) {
  MultibodySpec s;
  s.name = "block";
  BodySpec b;
  b.name = "block";
  b.mass = 800e3;
  b.com = Vec3(0.3, -0.2, 0.1);
  b.inertia = Vec3(2e7, 3e7, 4.5e7).asDiagonal();
  s.bodies.push_back(b);
  JointSpec j;
  j.name = "float";
  j.type = JointType::free;
  j.parent = "world";
  j.child = "block";
  s.joints.push_back(j);
  WorldFixture f(s, false);
  VectorXd x = f.world.initial_state();
  x.segment<3>(7) = Vec3(0.3, -0.5, 0.8);  // ω in the body frame, tumbling about all axes
  x.segment<3>(10) = Vec3(1.0, 2.0, -0.5);
  f.world.update(0.0, x);
  const Vec6 h0 = world_momentum(f.world.model(0), f.world.data(0));
  const double E0 = f.world.kinetic_energy();
  auto integ = make("rk4", *f.sys, 1e-3);
  integ->reset(0.0, x);
  integ->advance(5.0);
  f.world.update(5.0, integ->state());
  const Vec6 h1 = world_momentum(f.world.model(0), f.world.data(0));
  EXPECT_LT((h1.tail<3>() - h0.tail<3>()).norm(), 1e-9 * h0.tail<3>().norm());  // linear
  EXPECT_LT((h1.head<3>() - h0.head<3>()).norm(), 1e-8 * h0.head<3>().norm());  // angular about origin
  EXPECT_NEAR(f.world.kinetic_energy(), E0, 1e-8 * E0);
  EXPECT_NEAR(integ->state().segment<4>(3).norm(), 1.0, 1e-12);
}
