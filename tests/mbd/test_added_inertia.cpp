// A constant added spatial inertia per body (World::add_body_inertia): every algorithm sees
// the same inertia (hybrid dynamics with prescribed joints too), and adding a point mass as an
// added inertia equals a heavier body.
#include <scn/mbd/hybrid.hpp>
#include <scn/mbd/world.hpp>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <vector>

#include "test_models.hpp"

using namespace scn::mbd;
using Eigen::VectorXd;

namespace {

// A random symmetric positive definite 6×6 (a rigid body's spatial inertia at a random point).
Mat6 random_spd(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  const double m = 0.5 + u(rng);
  const Vec3 c = scn::test::random_vec(rng, 0.5);
  const Mat3 Ic = Vec3(u(rng), u(rng), u(rng)).asDiagonal();
  Mat6 I;
  I.topLeftCorner<3, 3>() = Ic - m * skew(c) * skew(c);
  I.topRightCorner<3, 3>() = m * skew(c);
  I.bottomLeftCorner<3, 3>() = -m * skew(c);
  I.bottomRightCorner<3, 3>() = m * Mat3::Identity();
  return I;
}

// Spatial inertia (about the point, [angular; linear]) of a point mass m located at the point.
Mat6 point_mass(double m) {
  Mat6 I = Mat6::Zero();
  I.bottomRightCorner<3, 3>() = m * Mat3::Identity();
  return I;
}

}  // namespace

class AddedInertiaTree : public ::testing::TestWithParam<int> {};

// ABA with added inertias equals (M + M_added)⁻¹ (τ − C) with M from CRBA and C from RNEA, and
// RNEA inverts ABA: the three algorithms use one inertia.
TEST_P(AddedInertiaTree, AbaEqualsCrbaSolveAndRneaInverts) {
  std::mt19937 rng(300 + GetParam());
  World w;
  const int mb = w.add_multibody(Model(scn::test::random_tree(4 + GetParam() % 7, rng)));
  const Model& m = w.model(mb);
  for (int i = 0; i < m.num_bodies(); i += 2)
    w.add_body_inertia({mb, i}, random_spd(rng), scn::test::random_vec(rng));
  Data& d = const_cast<Data&>(w.data(mb));
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  const VectorXd tau = VectorXd::Random(m.nv());
  for (int i = 0; i < m.num_bodies(); ++i) d.fext[i] << scn::test::random_vec(rng), scn::test::random_vec(rng);
  rnea(m, d, q, v, VectorXd::Zero(m.nv()));
  const VectorXd C = d.tau;
  crba(m, d, q);
  const Eigen::MatrixXd M = d.M;
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  ASSERT_EQ(llt.info(), Eigen::Success);
  const VectorXd expected = llt.solve(tau - C);
  aba(m, d, q, v, tau);
  EXPECT_LT((d.qdd - expected).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
  const VectorXd qdd = d.qdd;
  rnea(m, d, q, v, qdd);
  EXPECT_LT((d.tau - tau).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + tau.lpNorm<Eigen::Infinity>()));
  // The added part of M is Σ Jᵢᵀ I_added,i Jᵢ: M − M(without) is positive semi-definite.
  Data bare(m);
  crba(m, bare, q);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M - bare.M);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9 * M.norm());
}

// Hybrid dynamics (prescribed joints) sees the added inertia as ABA, CRBA and RNEA do: the
// efforts it returns, applied to ABA, reproduce its accelerations, and M q̈ + C = τ with M from
// CRBA (both with the added inertias).
TEST_P(AddedInertiaTree, HybridDynamicsUsesTheAddedInertia) {
  std::mt19937 rng(700 + GetParam());
  World w;
  const int mb = w.add_multibody(Model(scn::test::random_tree(4 + GetParam() % 7, rng)));
  const Model& m = w.model(mb);
  for (int i = 0; i < m.num_bodies(); ++i) w.add_body_inertia({mb, i}, random_spd(rng), scn::test::random_vec(rng));
  Data& d = const_cast<Data&>(w.data(mb));
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  const VectorXd tau = VectorXd::Random(m.nv()), qdd_p = VectorXd::Random(m.nv());
  std::vector<char> pres(static_cast<std::size_t>(m.num_bodies()));
  for (std::size_t i = 0; i < pres.size(); ++i) pres[i] = (i % 2 == 0) ? 1 : 0;
  for (auto& f : d.fext) f.setZero();
  hybrid_dynamics(m, d, q, v, tau, qdd_p, pres.data());
  const VectorXd qdd = d.qdd, total = d.tau;
  aba(m, d, q, v, total);
  EXPECT_LT((d.qdd - qdd).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + qdd.lpNorm<Eigen::Infinity>()));
  rnea(m, d, q, v, VectorXd::Zero(m.nv()));
  const VectorXd C = d.tau;
  crba(m, d, q);
  const VectorXd r = d.M * qdd + C - total;
  EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + total.lpNorm<Eigen::Infinity>()));
}

INSTANTIATE_TEST_SUITE_P(Seeds, AddedInertiaTree, ::testing::Range(1, 9));

// A point mass μ added as an inertia at a body point equals a body of mass m + μ with the
// centre of mass and inertia of the combination (parallel-axis theorem): same q̈ under the same
// forces. Checks the transform from the point (user frame) to the internal frame.
TEST(AddedInertia, PointMassEqualsHeavierBody) {
  std::mt19937 rng(7);
  const double m = 3.0, mu = 1.7;
  const Vec3 c(0.2, -0.1, 0.3), p(0.5, 0.4, -0.6);
  const Mat3 Ic = Vec3(0.4, 0.5, 0.6).asDiagonal();
  auto spec = [&](double mass, const Vec3& com, const Mat3& inertia) {
    MultibodySpec s;
    s.name = "float";
    s.bodies.push_back(BodySpec{"hull", mass, com, inertia, {}});
    JointSpec j;
    j.name = "free";
    j.type = JointType::free;
    j.parent = "world";
    j.child = "hull";
    j.child_frame.position = Vec3(0.1, 0.2, -0.3);  // internal frame away from the user origin
    j.child_frame.rotation = scn::test::random_rotation(rng);
    s.joints.push_back(j);
    return s;
  };
  // Combined body: centre of mass and inertia about it.
  const double M = m + mu;
  const Vec3 C = (m * c + mu * p) / M;
  auto shift = [](double mass, const Vec3& r) { return Mat3(mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose())); };
  const Mat3 Icomb = Ic + shift(m, c - C) + shift(mu, p - C);
  World a, b;
  a.add_multibody(Model(spec(m, c, Ic)));
  rng.seed(7);
  b.add_multibody(Model(spec(M, C, Icomb)));
  a.add_body_inertia({0, 0}, point_mass(mu), p);
  VectorXd x = a.initial_state();
  std::mt19937 r2(11);
  VectorXd q, v;
  scn::test::random_state(a.model(0), r2, q, v);
  x.head(7) = q;
  x.tail(6) = v;
  VectorXd qa(6), qb(6);
  a.set_joint_input(0, 0, 2, 0.7);
  b.set_joint_input(0, 0, 2, 0.7);
  a.set_joint_input(0, 0, 4, -1.3);
  b.set_joint_input(0, 0, 4, -1.3);
  a.accelerations(0.0, x, qa);
  b.accelerations(0.0, x, qb);
  EXPECT_LT((qa - qb).lpNorm<Eigen::Infinity>(), 1e-10 * (1.0 + qb.lpNorm<Eigen::Infinity>()));
  EXPECT_NEAR(a.kinetic_energy(), b.kinetic_energy(), 1e-10 * (1.0 + b.kinetic_energy()));
}

TEST(AddedInertia, RejectsAnUnsymmetricInertia) {
  World w;
  w.add_multibody(Model(scn::test::chain_spec(1)));
  Mat6 I = Mat6::Identity();
  I(0, 1) = 1.0;
  EXPECT_THROW(w.add_body_inertia({0, 0}, I, Vec3::Zero()), std::invalid_argument);
}
