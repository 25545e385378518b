#include <scn/mbd/algorithms.hpp>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "test_models.hpp"

using namespace scn::mbd;
using Eigen::VectorXd;

namespace {
void random_fext(const Model& m, Data& d, std::mt19937& rng) {
  for (int i = 0; i < m.num_bodies(); ++i) d.fext[i] << scn::test::random_vec(rng), scn::test::random_vec(rng);
}
}  // namespace

// Random trees of mixed joints, seeds fixed for reproducibility.
class RandomTree : public ::testing::TestWithParam<int> {};

TEST_P(RandomTree, RneaInvertsAba) {
  std::mt19937 rng(GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 9, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  VectorXd tau = VectorXd::Random(m.nv());
  random_fext(m, d, rng);
  aba(m, d, q, v, tau);
  const VectorXd qdd = d.qdd;
  rnea(m, d, q, v, qdd);
  EXPECT_LT((d.tau - tau).lpNorm<Eigen::Infinity>(), 1e-10 * (1.0 + tau.lpNorm<Eigen::Infinity>()))
      << "nv = " << m.nv();
}

TEST_P(RandomTree, AbaEqualsMassMatrixSolve) {
  std::mt19937 rng(100 + GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 9, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  const VectorXd tau = VectorXd::Random(m.nv());
  random_fext(m, d, rng);
  rnea(m, d, q, v, VectorXd::Zero(m.nv()));
  const VectorXd C = d.tau;  // C(q, v) − Jᵀ fext
  crba(m, d, q);
  const Eigen::MatrixXd M = d.M;
  EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  ASSERT_EQ(llt.info(), Eigen::Success) << "mass matrix not positive definite";
  const VectorXd expected = llt.solve(tau - C);
  aba(m, d, q, v, tau);
  EXPECT_LT((d.qdd - expected).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
}

TEST_P(RandomTree, KineticEnergyIsHalfVMv) {
  std::mt19937 rng(200 + GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 9, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  forward_kinematics(m, d, q, v);
  const double T = kinetic_energy(m, d);
  crba(m, d, q);
  EXPECT_NEAR(T, 0.5 * v.dot(d.M * v), 1e-10 * (1.0 + T));
}

TEST_P(RandomTree, PointVelocityIsDerivativeOfPosition) {
  // Checks the q̇ = G(q) v map: d/dt p(q(t)) along q̇ equals the point velocity.
  std::mt19937 rng(300 + GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 9, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  VectorXd qd(m.nq());
  qdot_from_v(m, q, v, qd);
  const double eps = 1e-6;
  const int b = m.num_bodies() - 1;
  const Vec3 pt(0.1, -0.2, 0.3);
  VectorXd qp = q + eps * qd, qm = q - eps * qd;
  forward_kinematics(m, d, qp, v);
  const Vec3 xp = point_position(m, d, b, pt);
  forward_kinematics(m, d, qm, v);
  const Vec3 xm = point_position(m, d, b, pt);
  forward_kinematics(m, d, q, v);
  EXPECT_LT(((xp - xm) / (2 * eps) - point_velocity(m, d, b, pt)).norm(), 1e-6);
  // The manifold increment agrees with the q̇ map to first order.
  VectorXd qi(m.nq());
  integrate(m, q, eps * v, qi);
  EXPECT_LT(((qi - q) / eps - qd).lpNorm<Eigen::Infinity>(), 1e-5);
}

TEST_P(RandomTree, PointAccelerationIsDerivativeOfVelocity) {
  std::mt19937 rng(400 + GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 9, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  const VectorXd tau = VectorXd::Random(m.nv());
  aba(m, d, q, v, tau);
  const VectorXd qdd = d.qdd;
  const int b = m.num_bodies() - 1;
  const Vec3 pt(0.3, 0.1, -0.2);
  const Vec3 acc = point_acceleration(m, d, b, pt);
  VectorXd qd(m.nq());
  qdot_from_v(m, q, v, qd);
  const double eps = 1e-6;
  const VectorXd qp = q + eps * qd, vp = v + eps * qdd, qm = q - eps * qd, vm = v - eps * qdd;
  forward_kinematics(m, d, qp, vp);
  const Vec3 velp = point_velocity(m, d, b, pt);
  forward_kinematics(m, d, qm, vm);
  const Vec3 velm = point_velocity(m, d, b, pt);
  EXPECT_LT(((velp - velm) / (2 * eps) - acc).norm(), 1e-5 * (1.0 + acc.norm()));
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomTree, ::testing::Range(1, 13));

TEST(Kinematics, EulerAnglesRoundTrip) {
  const Vec3 rpy(0.3, -0.7, 2.1);
  EXPECT_LT((euler_zyx(rotation_from_euler_zyx(rpy)) - rpy).norm(), 1e-12);
  // A pure yaw of 30° about world z.
  const Mat3 R = Eigen::AngleAxisd(M_PI / 6, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(euler_zyx(R).z(), M_PI / 6, 1e-12);
  EXPECT_NEAR(euler_zyx(R).x(), 0.0, 1e-12);
}

TEST(Kinematics, ChainTipPosition) {
  const Model m(scn::test::chain_spec(2));
  Data d(m);
  VectorXd q(2), v = VectorXd::Zero(2);
  q << M_PI / 2, -M_PI / 2;  // first link hangs down, second horizontal again
  forward_kinematics(m, d, q, v);
  const Vec3 tip = point_position(m, d, 1, Vec3(1.0, 0.0, 0.0));
  EXPECT_LT((tip - Vec3(1.0, 0.0, -1.0)).norm(), 1e-12);
  EXPECT_NEAR(euler_zyx(body_rotation(m, d, 0)).y(), M_PI / 2, 1e-7);  // pitch of link 0
}

TEST(Kinematics, GravityPotentialOfHorizontalChain) {
  const Model m(scn::test::chain_spec(2));
  Data d(m);
  VectorXd q(2), v = VectorXd::Zero(2);
  q << M_PI / 2, 0.0;  // hanging straight down
  forward_kinematics(m, d, q, v);
  EXPECT_NEAR(potential_energy(m, d, Vec3(0, 0, -9.81)), -19.62, 1e-12);
}

TEST(Chain, AbaMatchesMassMatrixOnTheRevoluteFastPath) {
  // Planar chains take the revolute/pure-translation path in ABA; CRBA uses the general one.
  for (int n : {1, 2, 7}) {
    const Model m(scn::test::chain_spec(n));
    Data d(m);
    std::mt19937 rng(n);
    VectorXd q, v;
    scn::test::random_state(m, rng, q, v);
    const VectorXd tau = VectorXd::Random(m.nv());
    random_fext(m, d, rng);
    rnea(m, d, q, v, VectorXd::Zero(m.nv()));
    const VectorXd C = d.tau;
    crba(m, d, q);
    const VectorXd expected = d.M.llt().solve(tau - C);
    aba(m, d, q, v, tau);
    EXPECT_LT((d.qdd - expected).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + expected.lpNorm<Eigen::Infinity>())) << n;
  }
}

TEST(Spatial, RevoluteInertiaTransformEqualsGeneral) {
  std::mt19937 rng(11);
  for (int k = 0; k < 10; ++k) {
    const double a = 0.7 * k - 2.0;
    Transform X;
    X.E = rot_z(a).transpose();
    X.r = scn::test::random_vec(rng, 2.0);
    const Mat6 M = spatial_inertia(2.0, scn::test::random_vec(rng), Vec3(1.0, 1.5, 2.0).asDiagonal());
    Mat6 fast;
    transform_inertia_revolute(std::cos(a), std::sin(a), X.r, M, fast);
    EXPECT_LT((fast - transform_inertia_to_parent(X, M)).norm(), 1e-12);
  }
}
