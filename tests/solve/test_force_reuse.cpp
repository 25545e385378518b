// The World reuses an evaluation at the same state (a step's first stage after the scenario's
// checks at the end of the step before) and evaluates again whenever something could have
// changed it. What is evaluated for the checks never changes what is integrated.
#include <gtest/gtest.h>

#include "solve_support.hpp"

namespace scn::test {
namespace {

// A constant push on the pendulum's joint that counts its evaluations; `history` makes its
// accept_step report a new sample (as a radiation convolution does).
class CountingPush final : public ForceElement {
 public:
  CountingPush(double t0, bool history) : ForceElement("push"), torque(t0), history_(history) {}
  double torque;
  int applied = 0;

 private:
  void do_apply(const World&, double, ForceAccumulator& acc) override {
    ++applied;
    acc.add_joint_force(0, 0, 0, torque);
  }
  bool do_accept_step(const World&, double) override { return history_; }
  bool history_;
};

struct Pushed {
  WorldFixture f{pendulum_spec(2.0, 1.5, 0.3, 0.1)};
  CountingPush* push;
  VecX x, xdot;
  explicit Pushed(bool history = false)
      : push(&f.world.add_force(std::make_unique<CountingPush>(5.0, history))), x(f.world.initial_state()),
        xdot(VecX::Zero(f.world.nx())) {
    x << 0.4, -0.2;
  }
};

TEST(ForceReuse, OnlyTheSameStateReusesTheForces) {
  Pushed p;
  World& w = p.f.world;
  w.update(1.0, p.x);
  EXPECT_EQ(p.push->applied, 1);
  w.rhs(1.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 1);  // reused
  const double qdd = p.xdot(1);
  w.update(1.0, p.x);
  EXPECT_EQ(p.push->applied, 2);  // update always evaluates
  w.accept_step(1.0, p.x);
  w.rhs(1.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 2);  // accepted where it was evaluated: still current
  EXPECT_EQ(p.xdot(1), qdd);
  w.rhs(1.0 + 1e-12, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 3);  // another time
  VecX y = p.x;
  y(1) = std::nextafter(y(1), 1.0);
  w.rhs(1.0 + 1e-12, y, p.xdot);
  EXPECT_EQ(p.push->applied, 4);  // another state
  w.accept_step(2.0, p.x);
  w.rhs(2.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 5);  // accepted elsewhere than evaluated
}

TEST(ForceReuse, ChangesOutsideTheStateAreSeen) {
  Pushed p;
  World& w = p.f.world;
  w.rhs(0.0, p.x, p.xdot);
  const double qdd0 = p.xdot(1);
  p.push->torque = 8.0;  // a setting changed without changed(): what the host's invalidation covers
  w.rhs(0.0, p.x, p.xdot);
  EXPECT_EQ(p.xdot(1), qdd0);  // not told: the evaluation at this state stands
  w.invalidate_forces();
  w.rhs(0.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 2);
  const double I = 0.3 + 2.0 * 1.5 * 1.5;  // about the joint
  EXPECT_NEAR(p.xdot(1) - qdd0, 3.0 / I, 1e-12);
  w.set_joint_input(0, 0, 0, 1.0);  // the World's own setters invalidate
  w.rhs(0.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 3);
  EXPECT_NEAR(p.xdot(1) - qdd0, 4.0 / I, 1e-12);
  w.prescribe(0, 0, MotionProfile::hold(0.0, 0.4));
  w.rhs(0.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 4);
  EXPECT_EQ(p.xdot(1), 0.0);
  w.release(0, 0);
  w.rhs(0.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 5);
  p.push->set_enabled(false);  // an element's own changes count (set_enabled, changed())
  w.rhs(0.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 5);
  EXPECT_NEAR(p.xdot(1) - qdd0, (1.0 - 5.0) / I, 1e-12);
}

TEST(ForceReuse, AHistorySampleMakesTheWorldEvaluateAgain) {
  Pushed p(true);
  World& w = p.f.world;
  w.update(1.0, p.x);
  w.accept_step(1.0, p.x);
  w.rhs(1.0, p.x, p.xdot);
  EXPECT_EQ(p.push->applied, 2);
}

// RK4 over 2 s with an event function that evaluates the world at every step end (as the
// scenario's checks do) gives the trajectory of the same run without it, bit for bit, with one
// evaluation fewer per step.
TEST(ForceReuse, ChecksAtEachStepLeaveTheTrajectoryAsItIs) {
  auto run = [](bool checks, int& applied) {
    Pushed p;
    auto rk4 = make("rk4", *p.f.sys, 1e-2);
    rk4->reset(0.0, p.x);
    if (checks)
      rk4->set_events({{"look", [&](double t, ConstVecRef x) {
                          p.f.world.update(t, x);
                          return 1.0;
                        }}});
    rk4->advance(2.0);
    applied = p.push->applied;
    return VecX(rk4->state());
  };
  int with = 0, without = 0;
  const VecX a = run(true, with), b = run(false, without);
  EXPECT_EQ(a, b);
  EXPECT_NE(a(0), 0.4);
  EXPECT_EQ(without, 4 * 200);
  EXPECT_EQ(with, 4 * 200 + 1);  // the reset's look, then every step end stands in for a first stage
}

}  // namespace
}  // namespace scn::test
