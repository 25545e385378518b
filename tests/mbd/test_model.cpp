#include <scn/mbd/model.hpp>

#include <gtest/gtest.h>

#include "test_models.hpp"

using namespace scn::mbd;

namespace {
std::string error_of(const MultibodySpec& s) {
  try {
    Model m(s);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(Model, ChainLayout) {
  Model m(scn::test::chain_spec(3));
  EXPECT_EQ(m.num_bodies(), 3);
  EXPECT_EQ(m.nq(), 3);
  EXPECT_EQ(m.nv(), 3);
  EXPECT_EQ(m.parent(0), -1);
  EXPECT_EQ(m.parent(2), 1);
  EXPECT_EQ(m.joint_index("J1"), 1);
}

TEST(Model, FreeAndSphericalHaveQuaternions) {
  std::mt19937 rng(1);
  MultibodySpec s = scn::test::random_tree(2, rng);
  s.joints[0].type = JointType::free;
  s.joints[1].type = JointType::spherical;
  s.joints[1].parent = "b0";
  Model m(s);
  EXPECT_EQ(m.nq(), 11);
  EXPECT_EQ(m.nv(), 9);
  const auto q = m.neutral();
  EXPECT_EQ(q(3), 1.0);
  EXPECT_EQ(q(7), 1.0);
}

TEST(Model, RejectsNonPositiveMass) {
  auto s = scn::test::chain_spec(2);
  s.bodies[1].mass = 0.0;
  const auto e = error_of(s);
  EXPECT_TRUE(has(e, "link1") && has(e, "mass")) << e;
}

TEST(Model, RejectsInertiaNotPositiveDefinite) {
  auto s = scn::test::chain_spec(2);
  s.bodies[0].inertia = Vec3(1.0, 1.0, -0.1).asDiagonal();
  const auto e = error_of(s);
  EXPECT_TRUE(has(e, "link0") && has(e, "positive definite")) << e;
}

TEST(Model, RejectsAsymmetricInertia) {
  auto s = scn::test::chain_spec(2);
  s.bodies[0].inertia(0, 1) = 0.01;
  EXPECT_TRUE(has(error_of(s), "symmetric"));
}

TEST(Model, RejectsTriangleInequality) {
  auto s = scn::test::chain_spec(2);
  s.bodies[1].inertia = Vec3(1.0, 1.0, 3.0).asDiagonal();
  const auto e = error_of(s);
  EXPECT_TRUE(has(e, "link1") && has(e, "triangle")) << e;
}

TEST(Model, RejectsLoop) {
  auto s = scn::test::chain_spec(3);
  s.joints[0].parent = "link2";  // link0 <- link2 <- link1 <- link0
  const auto e = error_of(s);
  EXPECT_TRUE(has(e, "loop")) << e;
}

TEST(Model, RejectsZeroAxis) {
  auto s = scn::test::chain_spec(2);
  s.joints[1].axis = Vec3::Zero();
  const auto e = error_of(s);
  EXPECT_TRUE(has(e, "J1") && has(e, "zero axis")) << e;
}

TEST(Model, RejectsUnknownParentAndDoubleParent) {
  auto s = scn::test::chain_spec(2);
  s.joints[1].parent = "nope";
  EXPECT_TRUE(has(error_of(s), "unknown parent body 'nope'"));
  s = scn::test::chain_spec(2);
  auto j = s.joints[1];
  j.name = "J9";
  s.joints.push_back(j);
  EXPECT_TRUE(has(error_of(s), "already has inboard joint"));
  s = scn::test::chain_spec(2);
  s.joints.pop_back();
  EXPECT_TRUE(has(error_of(s), "link1") && has(error_of(s), "no inboard joint"));
}
