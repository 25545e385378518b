// Static equilibrium: reference answers by hand (stretch m g L0 / EA, lever rule, a held
// pendulum's angle), singular directions, and the messages of cases that cannot balance.
#include <gtest/gtest.h>

#include <cmath>
#include <scn/solve/statics.hpp>

#include "../mbd/test_models.hpp"

using namespace scn;
using namespace scn::test;
using Eigen::VectorXd;

namespace {

constexpr double kG = 9.81;

MultibodySpec floating(const std::string& name, double mass, const Vec3& inertia, const Vec3& com = Vec3::Zero()) {
  MultibodySpec s;
  s.name = name;
  BodySpec b;
  b.name = name;
  b.mass = mass;
  b.com = com;
  b.inertia = inertia.asDiagonal();
  s.bodies.push_back(b);
  JointSpec j;
  j.name = name + "_free";
  j.type = JointType::free;
  j.parent = "world";
  j.child = name;
  s.joints.push_back(j);
  return s;
}

// Free-joint pose (x, y, z, quaternion from roll-pitch-yaw) into x.
void set_pose(const World& w, VectorXd& x, int mb, const Vec3& p, const Vec3& rpy) {
  const Eigen::Quaterniond q(rotation_from_euler_zyx(rpy));
  VectorXd pose(7);
  pose << p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z();
  w.set_joint_position(x, mb, 0, pose);
}

Wire::Params wire_params(double EA, double L0) {
  Wire::Params p;
  p.EA = EA;
  p.L0 = L0;
  return p;
}

}  // namespace

// A 50 t block hung on one 15 m wire (EA = 500 MN) from a point 30 m up: the hook is
// L0 (1 + m g / EA) below the point, i.e. the hand stretch m g / k with k = EA / L0.
TEST(Statics, BlockOnOneWireSettlesAtTheStretch) {
  const double m = 50e3, EA = 500e6, L0 = 15.0;
  World w;
  const int mb = w.add_multibody(Model(floating("Block", m, Vec3(8e4, 8e4, 1.3e5))));
  w.add_force(std::make_unique<Gravity>(Vec3(0, 0, -kG)));
  const Vec3 top(1.0, 2.0, 30.0), hook(0.0, 0.0, 1.0);
  auto& wire = w.add_force(std::make_unique<Wire>("W1", w, BodyRef::ground(), top, BodyRef{mb, 0}, hook, wire_params(EA, L0)));
  VectorXd x = w.initial_state();
  set_pose(w, x, mb, Vec3(2.5, 0.7, 12.0), Vec3(0.1, -0.05, 0.3));  // a rough guess
  const auto res = solve::solve_statics(w, x, std::vector<bool>(static_cast<std::size_t>(w.nv()), false));
  ASSERT_TRUE(res.converged) << res.message;
  const double stretch = m * kG / (EA / L0);
  w.update(0.0, res.x);
  const Vec3 p_hook = w.point_position(BodyRef{mb, 0}, hook);
  EXPECT_NEAR(p_hook.z(), top.z() - L0 - stretch, 1e-9);
  RecordProperty("hook_z_error_m", ::testing::PrintToString(std::abs(p_hook.z() - (top.z() - L0 - stretch))));
  EXPECT_NEAR(p_hook.x(), top.x(), 1e-9);
  EXPECT_NEAR(p_hook.y(), top.y(), 1e-9);
  EXPECT_NEAR(wire.elongation(), stretch, 1e-9);
  // The centre of mass hangs straight under the hook: roll and pitch level.
  const Vec3 rpy = w.body_euler_angles(BodyRef{mb, 0});
  EXPECT_NEAR(rpy.x(), 0.0, 1e-9);
  EXPECT_NEAR(rpy.y(), 0.0, 1e-9);
  ASSERT_EQ(res.wires.size(), 1u);
  EXPECT_NEAR(res.wires[0].tension, m * kG, 1e-6 * m * kG);
  // Nothing holds the yaw about the wire: reported, and it did not break the solve.
  EXPECT_NE(std::find(res.unconstrained.begin(), res.unconstrained.end(), "Block rz"), res.unconstrained.end());
  EXPECT_LE(res.residual, 1e-10 * m * kG * 1.0001);
}

// A beam on two wires at its ends with its centre of mass a from the first: the wires carry
// m g (L − a)/L and m g a/L. EA of each wire is in proportion to its load, so both stretch
// alike, the beam stays level, the wires vertical, and the lever rule holds exactly.
TEST(Statics, BeamOnTwoWiresSharesByLeverArms) {
  const double m = 20e3, L = 10.0, a = 3.0, L0 = 8.0;
  const double T1 = m * kG * (L - a) / L, T2 = m * kG * a / L;
  World w;
  const int mb = w.add_multibody(Model(floating("Beam", m, Vec3(1e3, 1.7e5, 1.7e5), Vec3(a, 0, 0))));
  w.add_force(std::make_unique<Gravity>(Vec3(0, 0, -kG)));
  const double EA1 = 1e8 * T1 / (m * kG), EA2 = 1e8 * T2 / (m * kG);
  auto& w1 = w.add_force(std::make_unique<Wire>("W1", w, BodyRef::ground(), Vec3(0, 0, 20), BodyRef{mb, 0},
                                                Vec3(0, 0, 0), wire_params(EA1, L0)));
  auto& w2 = w.add_force(std::make_unique<Wire>("W2", w, BodyRef::ground(), Vec3(L, 0, 20), BodyRef{mb, 0},
                                                Vec3(L, 0, 0), wire_params(EA2, L0)));
  VectorXd x = w.initial_state();
  set_pose(w, x, mb, Vec3(0.4, -0.3, 11.0), Vec3(0.0, 0.05, -0.04));
  const auto res = solve::solve_statics(w, x, std::vector<bool>(static_cast<std::size_t>(w.nv()), false));
  ASSERT_TRUE(res.converged) << res.message;
  w.update(0.0, res.x);
  EXPECT_NEAR(w1.total_tension() / (m * kG), T1 / (m * kG), 1e-9);
  RecordProperty("share_error", ::testing::PrintToString(std::abs(w1.total_tension() - T1) / (m * kG)));
  EXPECT_NEAR(w2.total_tension() / (m * kG), T2 / (m * kG), 1e-9);
  EXPECT_NEAR(w.body_euler_angles(BodyRef{mb, 0}).y(), 0.0, 1e-9);  // level
  const double stretch = T1 * L0 / EA1;
  EXPECT_NEAR(w.body_position(BodyRef{mb, 0}).z(), 20.0 - L0 - stretch, 1e-9);
}

// An arm on a free revolute joint (pivot at the origin, axis y, θ = 0 horizontal, +θ down)
// carries a block hung on a wire from its tip, and a constant joint torque τ holds it up.
// Moments about the pivot: τ + (m1 d + m2 · 2d) g cos θ = 0, so cos θ = −τ / ((m1 + 2 m2) d g).
TEST(Statics, HeldArmWithHungBlockSettlesAtTheMomentBalance) {
  const double m1 = 2e3, d = 4.0, m2 = 5e3;
  World w2;
  MultibodySpec s;
  s.name = "arm";
  BodySpec b;
  b.name = "Link";
  b.mass = m1;
  b.com = Vec3(d, 0, 0);
  b.inertia = Vec3(100.0, m1 * d * d / 3, m1 * d * d / 3).asDiagonal();
  s.bodies.push_back(b);
  JointSpec j;
  j.name = "J1";
  j.type = JointType::revolute;
  j.parent = "world";
  j.child = "Link";
  j.axis = Vec3::UnitY();
  s.joints.push_back(j);
  const int a = w2.add_multibody(Model(s));
  const int blk = w2.add_multibody(Model(floating("Block", m2, Vec3(4e3, 4e3, 6e3))));
  w2.add_force(std::make_unique<Gravity>(Vec3(0, 0, -kG)));
  w2.add_force(std::make_unique<Wire>("W1", w2, BodyRef{a, 0}, Vec3(2 * d, 0, 0), BodyRef{blk, 0}, Vec3(0, 0, 1),
                                      wire_params(2e8, 6.0)));
  const double theta = M_PI / 3;  // the answer: cos θ = 1/2
  const double tau = -0.5 * (m1 + 2 * m2) * d * kG;
  w2.set_joint_input(a, 0, 0, tau);
  VectorXd x = w2.initial_state();
  w2.set_joint_position(x, a, 0, VectorXd::Constant(1, 0.7));  // 40 deg: a guess
  set_pose(w2, x, blk, Vec3(4.0, 0.5, -12.0), Vec3(0, 0, 0));
  const auto res = solve::solve_statics(w2, x, std::vector<bool>(static_cast<std::size_t>(w2.nv()), false));
  ASSERT_TRUE(res.converged) << res.message;
  w2.update(0.0, res.x);
  EXPECT_NEAR(w2.joint_position(a, 0), theta, 1e-9);
  RecordProperty("angle_error_rad", ::testing::PrintToString(std::abs(w2.joint_position(a, 0) - theta)));
  ASSERT_EQ(res.wires.size(), 1u);
  EXPECT_NEAR(res.wires[0].tension / (m2 * kG), 1.0, 1e-9);
}

// Held coordinates stay where they were given; the free link below hangs straight down.
TEST(Statics, HeldJointStaysAtItsInitialPosition) {
  World w;
  const int mb = w.add_multibody(Model(test::chain_spec(2)));
  w.add_force(std::make_unique<Gravity>(Vec3(0, 0, -kG)));
  VectorXd x = w.initial_state();
  w.set_joint_position(x, mb, 0, VectorXd::Constant(1, 0.3));
  w.set_joint_position(x, mb, 1, VectorXd::Constant(1, 0.2));
  const auto res = solve::solve_statics(w, x, solve::held_mask(w, {{mb, 0}}));
  ASSERT_TRUE(res.converged) << res.message;
  w.update(0.0, res.x);
  EXPECT_EQ(w.joint_position(mb, 0), 0.3);
  // The free second link hangs straight down: θ1 + θ2 = π/2.
  EXPECT_NEAR(w.joint_position(mb, 0) + w.joint_position(mb, 1), M_PI / 2, 1e-9);
}

// Too short to reach: the block is lashed to the ground by a 2 m wire and hung from a hook
// 30 m up on a 15 m wire; the gap of about 30 − 2 − 2 m can only be closed by stretching the
// wires far beyond any steel rope, and the message names the body and both wires.
TEST(Statics, WiresTooShortToReachGiveAClearMessage) {
  World w;
  const int mb = w.add_multibody(Model(floating("Block", 50e3, Vec3(8e4, 8e4, 1.3e5))));
  w.add_force(std::make_unique<Gravity>(Vec3(0, 0, -kG)));
  w.add_force(std::make_unique<Wire>("W1", w, BodyRef::ground(), Vec3(0, 0, 30), BodyRef{mb, 0}, Vec3(0, 0, 1),
                                     wire_params(500e6, 15.0)));
  w.add_force(std::make_unique<Wire>("Lashing", w, BodyRef::ground(), Vec3(0, 0, 0), BodyRef{mb, 0}, Vec3(0, 0, -1),
                                     wire_params(500e6, 2.0)));
  VectorXd x = w.initial_state();
  set_pose(w, x, mb, Vec3(0, 0, 10), Vec3::Zero());
  const auto res = solve::solve_statics(w, x, std::vector<bool>(static_cast<std::size_t>(w.nv()), false));
  EXPECT_FALSE(res.converged);
  EXPECT_NE(res.message.find("body Block: the wires W1, Lashing cannot reach it"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("too short by"), std::string::npos) << res.message;
}

// A body that nothing holds up: the residual is its weight, in a direction with no stiffness.
TEST(Statics, UnsupportedBodyIsNamedWithItsWeight) {
  const double m = 1e3;
  World w;
  w.add_multibody(Model(floating("Crate", m, Vec3(100, 100, 100))));
  w.add_force(std::make_unique<Gravity>(Vec3(0, 0, -kG)));
  solve::StaticsOptions o;
  o.max_relaxation_steps = 50;
  o.max_phases = 2;
  const auto res = solve::solve_statics(w, w.initial_state(), std::vector<bool>(6, false), o);
  EXPECT_FALSE(res.converged);
  EXPECT_EQ(res.residual_at, "Crate z");
  EXPECT_NEAR(res.residual, m * kG, 1e-6 * m * kG);
  EXPECT_NE(res.message.find("coordinate Crate z: residual 9.81e+03 N"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("nothing holds it"), std::string::npos) << res.message;
}

// Already in equilibrium: no iteration at all.
TEST(Statics, EquilibriumInputNeedsNoIteration) {
  World w;
  const int mb = w.add_multibody(Model(test::chain_spec(3)));
  w.add_force(std::make_unique<Gravity>(Vec3(0, 0, -kG)));
  VectorXd x = w.initial_state();
  w.set_joint_position(x, mb, 0, VectorXd::Constant(1, M_PI / 2));
  const auto res = solve::solve_statics(w, x, std::vector<bool>(3, false));
  ASSERT_TRUE(res.converged);
  EXPECT_EQ(res.iterations, 0);
  EXPECT_EQ(res.method, "none");
}
