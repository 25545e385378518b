// The shipped force modules and actor kinds against reference answers (static builds of the
// same sources, no dlopen).
#include <gtest/gtest.h>

#include <cmath>

#include "shipped_fixtures.hpp"

namespace scn::test {
namespace {

using mbd::JointType;
using mbd::Vec3;
using plugin::Settings;

TEST(DamperModule, ForceIsLinearAndQuadraticInVelocity) {
  const double m = 4.0, c = 10.0, c2 = 3.0;
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitX(), m)));
  Settings s;
  s.set("linear", num(c));
  s.set("quadratic", num(c2));
  add(w, "damper", "D", body_target({0, 0}), s);
  Eigen::VectorXd x = w.initial_state(), qdd(1);
  for (double v : {0.5, -2.0}) {
    x(1) = v;
    w.accelerations(0.0, x, qdd);
    EXPECT_NEAR(qdd(0) * m, -c * v - c2 * std::abs(v) * v, 1e-10);  // F = −c·v − c₂|v|v
  }
}

TEST(DamperModule, RotationalDampingIsTorqueProportionalToRate) {
  const double Izz = 2.5, cr = 7.0;
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::revolute, Vec3::UnitZ(), 1.0, Vec3::Zero(), {2, 2, Izz})));
  Settings s;
  s.set("linear", num(0.0));
  s.set("angular", num(cr));
  add(w, "damper", "D", body_target({0, 0}), s);
  Eigen::VectorXd x = w.initial_state(), qdd(1);
  x(1) = 0.8;
  w.accelerations(0.0, x, qdd);
  EXPECT_NEAR(qdd(0) * Izz, -cr * 0.8, 1e-10);
}

TEST(SpringDamperModule, StaticDeflectionIsWeightOverStiffness) {
  const double m = 1000.0, k = 2.0e5, L = 1.0;
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitZ(), m)));
  add(w, "gravity", "G", {}, {});
  Settings s;
  s.set("from", point(mbd::BodyRef::ground(), Vec3::Zero()));
  s.set("to", point({0, 0}, Vec3::Zero()));
  s.set("stiffness", num(k));
  s.set("damping", num(2.0 * std::sqrt(k * m)));  // critically damped
  s.set("length", num(L));
  add(w, "spring_damper", "S", {}, s);
  const double z_ref = -(L + m * g0 / k);
  // Equilibrium exactly at the reference answer...
  Eigen::VectorXd x = w.initial_state(), qdd(1);
  x(0) = z_ref;
  w.accelerations(0.0, x, qdd);
  EXPECT_NEAR(qdd(0), 0.0, 1e-9);
  // ...and the motion from the unstretched length settles there.
  x(0) = -L;
  x = settle(w, x, 5.0);
  EXPECT_NEAR(x(0), z_ref, 1e-6);
  EXPECT_NEAR(x(1), 0.0, 1e-6);
}

TEST(ContactModule, PointRestsAtPenetrationWeightOverStiffness) {
  const double m = 50.0, k = 1.0e6;
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitZ(), m)));
  add(w, "gravity", "G", {}, {});
  Settings s;
  s.set("with", body_ref(mbd::BodyRef::ground(), "ground"));
  s.set("stiffness", num(k));
  s.set("damping", num(2.0 * std::sqrt(k * m)));
  s.set("contact_point", point({0, 0}, Vec3::Zero()));
  add(w, "contact", "C", body_target({0, 0}), s);
  Eigen::VectorXd x = w.initial_state();
  x(0) = 0.01;  // dropped from 1 cm
  x = settle(w, x, 2.0, 2e-4);
  EXPECT_NEAR(-x(0), m * g0 / k, 1e-9);
  const auto& c = plugin::unwrap(w.force("C"));
  EXPECT_NE(&c, &w.force("C"));
  w.update(2.0, x);
  ASSERT_TRUE(plugin::observable(w.force("C"), "contact_force").has_value());
  EXPECT_NEAR(*plugin::observable(w.force("C"), "contact_force"), m * g0, 1e-6);
  EXPECT_FALSE(plugin::observable(w.force("C"), "nonsense").has_value());
  EXPECT_FALSE(plugin::observable(w.force("G"), "contact_force").has_value());
}

TEST(ContactModule, BoxRestsOnFourCorners) {
  const double m = 800.0, k = 1.0e7;
  auto spec = one_body("m", JointType::prismatic, Vec3::UnitZ(), m);
  spec.bodies[0].shape.kind = mbd::Shape::Kind::box;
  spec.bodies[0].shape.size = Vec3(4.0, 2.0, 1.0);
  mbd::World w;
  w.add_multibody(mbd::Model(spec));
  add(w, "gravity", "G", {}, {});
  Settings s;
  s.set("with", body_ref(mbd::BodyRef::ground(), "ground"));
  s.set("stiffness", num(k));
  s.set("damping", num(2.0 * std::sqrt(4.0 * k * m) / 4.0));
  add(w, "contact", "C", body_target({0, 0}), s);
  Eigen::VectorXd x = w.initial_state();
  x(0) = 0.5;  // bottom face touching the ground
  x = settle(w, x, 2.0, 2e-4);
  EXPECT_NEAR(0.5 - x(0), m * g0 / (4.0 * k), 1e-9);
}

TEST(ContactModule, SlidingFrictionIsMuTimesNormalForce) {
  const double m = 10.0, k = 1.0e5, mu = 0.4, depth = 1e-3;
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitX(), m)));
  Settings s;
  s.set("with", body_ref(mbd::BodyRef::ground(), "ground"));
  s.set("stiffness", num(k));
  s.set("friction", num(mu));
  s.set("contact_point", point({0, 0}, Vec3(0.0, 0.0, -depth)));  // 1 mm below the ground
  add(w, "contact", "C", body_target({0, 0}), s);
  Eigen::VectorXd x = w.initial_state(), qdd(1);
  x(1) = 1.0;  // sliding at 1 m/s, far above the slip velocity
  w.accelerations(0.0, x, qdd);
  EXPECT_NEAR(qdd(0) * m, -mu * k * depth, 1e-9);
  x(1) = 0.001;  // below the slip velocity: proportional to speed
  w.accelerations(0.0, x, qdd);
  EXPECT_NEAR(qdd(0) * m, -mu * k * depth * 0.001 / 0.01, 1e-9);
}

TEST(GravityModule, DefaultAndGivenVector) {
  {  // no setting: the environment's standard gravity
    mbd::World w;
    w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitZ(), 3.0)));
    add(w, "gravity", "G", {}, Settings{});
    Eigen::VectorXd qdd(1);
    w.accelerations(0.0, w.initial_state(), qdd);
    EXPECT_NEAR(qdd(0), -9.80665, 1e-12);
  }
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitZ(), 3.0)));
  Settings s;
  Settings::Value g;
  g.kind = plugin::ValueKind::vector3;
  g.vector = {0.0, 0.0, -1.62};
  s.set("g", g);
  add(w, "gravity", "G", {}, s);
  Eigen::VectorXd qdd(1);
  w.accelerations(0.0, w.initial_state(), qdd);
  EXPECT_NEAR(qdd(0), -1.62, 1e-12);
}


TEST(JointActor, ReachesItsTargetAndHoldsIt) {
  mbd::World w;
  w.add_multibody(mbd::Model(pendulum()));
  add(w, "gravity", "G", {}, {});
  Settings s;
  s.set("rate", num(0.2));
  s.set("target", num(0.5));
  s.set("mode", sym("servo"));
  auto b = registry().create_actor("joint", w, joint_target(), s);
  Eigen::VectorXd x = w.initial_state();
  x(0) = 1.2;  // start below the target; the actor moves towards it whatever the sign of rate
  Driver d(w, x);
  const double t_done = d.run(*b, 0.01, 30.0);
  EXPECT_LT(t_done, 30.0) << "check() never became true";
  EXPECT_GT(t_done, (1.2 - 0.5) / 0.2 - 0.05);  // not before the reference got there
  EXPECT_NEAR(w.joint_position(0, 0), 0.5, 1e-3);
  // Held after the end (at_end = hold), against gravity.
  d.integ->advance(d.c.t + 5.0);
  w.update(d.integ->time(), d.integ->state());
  EXPECT_NEAR(w.joint_position(0, 0), 0.5, 2e-3);
  // The PID's effort balances gravity: m·g·d·cos θ about the pivot (θ from the horizontal).
  const auto torque = plugin::observable(w.force("joint_pid:J1"), "torque");
  ASSERT_TRUE(torque.has_value());
  EXPECT_NEAR(std::abs(*torque), 10.0 * g0 * 1.0 * std::cos(w.joint_position(0, 0)), 0.5);
}

TEST(JointActor, TracksAVelocitySetpoint) {
  mbd::World w;
  w.add_multibody(mbd::Model(pendulum()));
  add(w, "gravity", "G", {}, {});
  Settings s;
  s.set("rate", num(-0.1));
  s.set("mode", sym("servo"));
  auto b = registry().create_actor("joint", w, joint_target(), s);
  Eigen::VectorXd x = w.initial_state();
  x(0) = M_PI / 2;
  Driver d(w, x);
  d.run(*b, 0.01, 6.0, false);
  EXPECT_NEAR(w.joint_position(0, 0), M_PI / 2 - 0.6, 5e-3);
  EXPECT_NEAR(w.joint_velocity(0, 0), -0.1, 5e-3);
}

TEST(JointActor, RejectsANonJointTarget) {
  mbd::World w;
  w.add_multibody(mbd::Model(pendulum()));
  Settings s;
  s.set("rate", num(0.1));
  EXPECT_THROW((void)registry().create_actor("joint", w, body_target({0, 0}), s), plugin::CreateError);
  Settings none;
  try {
    (void)registry().create_actor("joint", w, joint_target(), none);
    FAIL();
  } catch (const plugin::CreateError& e) {
    EXPECT_TRUE(e.setting_error());
    EXPECT_NE(std::string(e.what()).find("setting 'rate' is required"), std::string::npos) << e.what();
  }
}

TEST(WireActor, PaysInToTheTargetLength) {
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitZ(), 100.0)));
  add(w, "gravity", "G", {}, {});
  mbd::Wire::Params p;
  p.EA = 1e7;
  p.L0 = 10.0;
  p.damping = 0.05;
  auto& wire = w.add_force(std::make_unique<mbd::Wire>("W1", w, mbd::BodyRef::ground(), Vec3::Zero(),
                                                       mbd::BodyRef{0, 0}, Vec3::Zero(), p));
  plugin::Target t;
  t.kind = plugin::TargetKind::wire;
  t.wire = &wire;
  t.name = "W1";
  Settings s;
  s.set("rate", num(-0.5));
  s.set("length", num(8.0));
  auto b = registry().create_actor("wire", w, t, s);
  Eigen::VectorXd x = w.initial_state();
  x(0) = -10.0;
  Driver d(w, x);
  const double t_done = d.run(*b, 0.01, 10.0);
  EXPECT_NEAR(t_done, 4.0, 0.011);
  EXPECT_DOUBLE_EQ(wire.unstretched_length(t_done + 1.0), 8.0);  // exactly the target, rate 0
  EXPECT_EQ(wire.pay_rate(), 0.0);
}

TEST(BodyActor, AppliesItsForceOnlyDuringTheAction) {
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitX(), 2.0)));
  Settings s;
  Settings::Value f;
  f.kind = plugin::ValueKind::vector3;
  f.vector = {6.0, 0.0, 0.0};
  s.set("force", f);
  auto b = registry().create_actor("body", w, body_target({0, 0}), s);
  Driver d(w, w.initial_state());
  d.run(*b, 0.01, 1.0, false);
  EXPECT_NEAR(w.joint_velocity(0, 0), 3.0 * 1.0, 1e-9);  // a = F/m for 1 s
  d.integ->advance(2.0);
  EXPECT_NEAR(d.integ->state()(1), 3.0, 1e-9);  // no force afterwards
}

TEST(BodyActor, SwitchesAForceModuleForItsWindow) {
  mbd::World w;
  w.add_multibody(mbd::Model(one_body("m", JointType::prismatic, Vec3::UnitX(), 1.0)));
  Settings ds;
  ds.set("linear", num(1.0));
  add(w, "damper", "Drag", body_target({0, 0}), ds);
  w.force("Drag").set_enabled(false);
  Settings s;
  s.set("module", body_ref({}, "Drag"));
  auto b = registry().create_actor("body", w, body_target({0, 0}), s);
  TestContext c(w);
  b->begin(c);
  EXPECT_TRUE(w.force("Drag").enabled());
  b->end(c, true);
  EXPECT_FALSE(w.force("Drag").enabled());
  EXPECT_EQ(c.discontinuities, 2);
}

}  // namespace
}  // namespace scn::test
