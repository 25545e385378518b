// Wires: static tension per part, hook frequency, slack, spring compression, paying in.
#include <gtest/gtest.h>

#include <cmath>

#include "solve_support.hpp"

using namespace scn;
using namespace scn::test;
using Eigen::VectorXd;

namespace {

constexpr double kG = 9.80665;  // standard gravity, mbd::Gravity's default
constexpr double kMass = 2000.0;   // kg
constexpr double kEA = 1e7;        // N per part
constexpr int kParts = 4;
constexpr double kL0 = 10.0;       // m per part
const Vec3 kSheave(0.0, 0.0, 20.0);  // world point the falls hang from

MultibodySpec block_spec() {
  MultibodySpec s;
  s.name = "block";
  BodySpec b;
  b.name = "block";
  b.mass = kMass;
  b.inertia = Vec3(800.0, 900.0, 1000.0).asDiagonal();
  s.bodies.push_back(b);
  JointSpec j;
  j.name = "float";
  j.type = JointType::free;
  j.parent = "world";
  j.child = "block";
  s.joints.push_back(j);
  return s;
}

struct Hoist {
  WorldFixture f{block_spec()};
  Wire* wire = nullptr;
  explicit Hoist(Wire::Type type = Wire::Type::wire, double damping = 0.0) {
    Wire::Params p;
    p.type = type;
    p.EA = kEA;
    p.parts = kParts;
    p.L0 = kL0;
    p.damping = damping;
    wire = &f.world.add_force(std::make_unique<Wire>("W1", f.world, BodyRef::ground(), kSheave,
                                                     f.world.body("block", "block"), Vec3::Zero(), p));
  }
  // State with the block's hook point at distance l below the sheave.
  VectorXd at_length(double l) const {
    VectorXd x = f.world.initial_state();
    x(2) = kSheave.z() - l;
    return x;
  }
  double static_length() const { return kL0 * (1.0 + kMass * kG / (kParts * kEA)); }
};

}  // namespace

TEST(Wire, StaticTensionPerPartIsWeightOverParts) {
  Hoist h;
  const VectorXd x = h.at_length(h.static_length());
  VectorXd qdd(h.f.world.nv());
  h.f.world.accelerations(0.0, x, qdd);
  EXPECT_NEAR(h.wire->tension_per_part(), kMass * kG / kParts, 1e-9 * kMass * kG);
  EXPECT_NEAR(h.wire->total_tension(), kMass * kG, 1e-9 * kMass * kG);
  EXPECT_FALSE(h.wire->slack());
  EXPECT_NEAR(h.wire->length(), h.static_length(), 1e-12);
  EXPECT_LT(qdd.lpNorm<Eigen::Infinity>(), 1e-9);  // at rest in equilibrium
}

TEST(Wire, VerticalFrequencyIsSqrtOfHookStiffnessOverMass) {
  Hoist h;
  const double omega = std::sqrt(kParts * kEA / (kL0 * kMass));
  auto integ = make("rk4", *h.f.sys, 1e-4);
  // Amplitude below the static stretch (4.9 mm) so the wire never goes slack.
  integ->reset(0.0, h.at_length(h.static_length() + 0.002));
  const int vz = h.f.world.nq() + 5;  // vertical velocity of the block origin
  integ->set_events({{"vz", [vz](double, solve::ConstVecRef s) { return s(vz); }, solve::Direction::falling}});
  const auto a = integ->advance(2.0);
  const auto b = integ->advance(2.0);
  ASSERT_TRUE(a.event_fired() && b.event_fired());
  EXPECT_NEAR((b.t - a.t) * omega / (2 * M_PI), 1.0, 1e-4);
}

TEST(Wire, SlackWireExertsNothing) {
  Hoist h;
  VectorXd qdd(h.f.world.nv());
  h.f.world.accelerations(0.0, h.at_length(kL0 - 0.5), qdd);
  EXPECT_TRUE(h.wire->slack());
  EXPECT_EQ(h.wire->tension_per_part(), 0.0);
  EXPECT_NEAR(qdd(5), -kG, 1e-12);  // free fall
  EXPECT_NEAR(qdd.head<5>().norm(), 0.0, 1e-12);
}

TEST(Wire, SpringTakesCompression) {
  Hoist h(Wire::Type::spring);
  VectorXd qdd(h.f.world.nv());
  const double l = kL0 - 0.01;
  h.f.world.accelerations(0.0, h.at_length(l), qdd);
  const double t = kEA * (l - kL0) / kL0;  // negative: compression
  EXPECT_NEAR(h.wire->tension_per_part(), t, 1e-9 * std::abs(t));
  // The compressed spring pushes the block down, away from the sheave.
  EXPECT_NEAR(qdd(5), -kG + kParts * t / kMass, 1e-9);
}

TEST(Wire, PayingInRaisesTheHookAtTheRateOfL0) {
  // Convention: pay rate = dL0/dt of each part (the hook's rate); the drum reels n times that.
  Hoist h(Wire::Type::wire, 0.02);
  const double rate = -0.1;  // m/s, hauling in
  h.wire->set_pay_rate(rate, 0.0);
  auto integ = make("rk4", *h.f.sys, 1e-3);
  integ->reset(0.0, h.at_length(h.static_length()));
  integ->advance(3.0);
  const double eps = kMass * kG / (kParts * kEA);  // steady strain carried by the moving falls
  const double vz = integ->state()(h.f.world.nq() + 5);
  EXPECT_NEAR(vz, -rate * (1.0 + eps), 1e-6);
  EXPECT_NEAR(h.wire->unstretched_length(3.0), kL0 + 3.0 * rate, 1e-12);
  // Rise of the block equals the change of the stretched fall length.
  h.f.world.update(3.0, integ->state());
  EXPECT_NEAR(h.wire->length(), h.wire->unstretched_length(3.0) * (1.0 + eps), 1e-5);
}

TEST(Wire, RejectsBadParameters) {
  WorldFixture f(block_spec());
  Wire::Params p;
  p.EA = -1.0;
  EXPECT_THROW(Wire("W", f.world, BodyRef::ground(), Vec3::Zero(), {0, 0}, Vec3::Zero(), p), std::invalid_argument);
  p.EA = 1.0;
  p.parts = 0;
  EXPECT_THROW(Wire("W", f.world, BodyRef::ground(), Vec3::Zero(), {0, 0}, Vec3::Zero(), p), std::invalid_argument);
}

namespace {
// Applies a constant force at a body point, in world or body axes.
class PointForce final : public ForceElement {
 public:
  PointForce(BodyRef b, Vec3 F, Vec3 p, bool body_axes) : ForceElement("push"), b_(b), F_(F), p_(p), body_(body_axes) {}

 private:
  void do_apply(const World&, double, ForceAccumulator& acc) override {
    if (body_) acc.add_body_force_at_body_point(b_, F_, p_);
    else acc.add_force_at_body_point(b_, F_, p_);
  }
  BodyRef b_;
  Vec3 F_, p_;
  bool body_;
};
}  // namespace

TEST(ForceElements, BodyAndWorldAxesAgreeWhenRotated) {
  // A free body yawed by 90°: a body-axes force along x equals a world-axes force along y.
  for (bool body_axes : {true, false}) {
    WorldFixture f(block_spec(), false);
    const Vec3 F = body_axes ? Vec3(100.0, 0.0, 0.0) : Vec3(0.0, 100.0, 0.0);
    f.world.add_force(std::make_unique<PointForce>(f.world.body("block", "block"), F, Vec3(0.0, 0.0, 1.0), body_axes));
    VectorXd x = f.world.initial_state();
    x.segment<4>(3) << std::cos(M_PI / 4), 0.0, 0.0, std::sin(M_PI / 4);  // yaw 90°
    VectorXd qdd(6);
    f.world.accelerations(0.0, x, qdd);
    // The body is at rest, so the body-frame origin acceleration is the classical one.
    const Vec3 a_world = f.world.body_rotation(f.world.body("block", "block")) * qdd.tail<3>();
    EXPECT_LT((a_world - Vec3(0.0, 100.0 / kMass, 0.0)).norm(), 1e-12) << body_axes;
    EXPECT_NEAR(f.world.body_euler_angles(f.world.body("block", "block")).z(), M_PI / 2, 1e-12);
  }
}
