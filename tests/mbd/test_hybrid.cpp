// Hybrid dynamics against ABA and RNEA on random trees, and the motion profile's closed forms.
#include <scn/mbd/hybrid.hpp>
#include <scn/mbd/profile.hpp>

#include <gtest/gtest.h>

#include <vector>

#include "test_models.hpp"

using namespace scn::mbd;
using Eigen::VectorXd;

namespace {

void random_fext(const Model& m, Data& d, std::mt19937& rng) {
  for (int i = 0; i < m.num_bodies(); ++i) d.fext[i] << scn::test::random_vec(rng), scn::test::random_vec(rng);
}

double rel(const VectorXd& a, const VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / (1.0 + b.lpNorm<Eigen::Infinity>());
}

}  // namespace

class HybridTree : public ::testing::TestWithParam<int> {};

// Applying the computed efforts to ABA reproduces the prescribed accelerations and the free ones.
TEST_P(HybridTree, EffortsReproduceAccelerationsUnderAba) {
  std::mt19937 rng(300 + GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 12, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  const VectorXd tau = VectorXd::Random(m.nv());
  const VectorXd qdd_p = VectorXd::Random(m.nv());
  std::vector<char> pres(m.num_bodies());
  std::bernoulli_distribution coin(0.5);
  for (auto& p : pres) p = coin(rng) ? 1 : 0;
  random_fext(m, d, rng);
  const auto fext = d.fext;
  hybrid_dynamics(m, d, q, v, tau, qdd_p, pres.data());
  const VectorXd qdd = d.qdd, total = d.tau;
  for (int i = 0; i < m.num_bodies(); ++i)
    for (int k = 0; k < m.joint_nv(i); ++k) {
      const int c = m.idx_v(i) + k;
      if (pres[i]) EXPECT_EQ(qdd(c), qdd_p(c));
      else EXPECT_EQ(total(c), tau(c));
    }
  d.fext = fext;
  aba(m, d, q, v, total);
  EXPECT_LT(rel(d.qdd, qdd), 1e-9) << "nv = " << m.nv();
}

TEST_P(HybridTree, NothingPrescribedIsAba) {
  std::mt19937 rng(400 + GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 12, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  const VectorXd tau = VectorXd::Random(m.nv());
  const std::vector<char> pres(m.num_bodies(), 0);
  random_fext(m, d, rng);
  const auto fext = d.fext;
  aba(m, d, q, v, tau);
  const VectorXd expected = d.qdd;
  d.fext = fext;
  hybrid_dynamics(m, d, q, v, tau, VectorXd::Zero(m.nv()), pres.data());
  EXPECT_LT(rel(d.qdd, expected), 1e-12);
}

TEST_P(HybridTree, EverythingPrescribedIsRnea) {
  std::mt19937 rng(500 + GetParam());
  const Model m(scn::test::random_tree(4 + GetParam() % 12, rng));
  Data d(m);
  VectorXd q, v;
  scn::test::random_state(m, rng, q, v);
  const VectorXd qdd = VectorXd::Random(m.nv());
  const std::vector<char> pres(m.num_bodies(), 1);
  random_fext(m, d, rng);
  const auto fext = d.fext;
  rnea(m, d, q, v, qdd);
  const VectorXd expected = d.tau;
  d.fext = fext;
  // Known forces on prescribed coordinates are carried into the total: give zero here.
  hybrid_dynamics(m, d, q, v, VectorXd::Zero(m.nv()), qdd, pres.data());
  EXPECT_LT(rel(d.tau, expected), 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Seeds, HybridTree, ::testing::Range(0, 24));

// ---- motion profile ----

TEST(MotionProfile, CruiseWithoutRampIsLinear) {
  const auto p = MotionProfile::move(2.0, 1.0, 0.0, 0.5, MotionProfile::kInfinity, std::nullopt);
  EXPECT_DOUBLE_EQ(p.position(6.0), 1.0 + 0.5 * 4.0);
  EXPECT_DOUBLE_EQ(p.rate(6.0), 0.5);
  EXPECT_EQ(p.acceleration(6.0), 0.0);
  EXPECT_NEAR(*p.time_of(3.0, 2.0), 6.0, 1e-12);
  EXPECT_FALSE(p.time_of(0.0, 2.0).has_value());
  EXPECT_EQ(p.rest_time(), MotionProfile::kInfinity);
}

// Trapezoid from rest to rest over distance D at rate r and acceleration A:
// duration D/r + r/A, and q(t) continuous with q̇ ≤ r.
TEST(MotionProfile, TrapezoidLandsOnTarget) {
  const double D = 10.0, r = 2.0, A = 0.5;
  const auto p = MotionProfile::move(0.0, 0.0, 0.0, r, A, D);
  EXPECT_NEAR(p.rest_time(), D / r + r / A, 1e-12);
  EXPECT_EQ(*p.rest_position(), D);
  EXPECT_NEAR(p.position(r / A), 0.5 * r * r / A, 1e-12);
  EXPECT_NEAR(p.rate(0.5 * p.rest_time()), r, 1e-12);
  EXPECT_NEAR(*p.time_of(D, 0.0), p.rest_time(), 1e-6);
  for (int k = 1; k < p.num_segments(); ++k) {
    const auto& s0 = p.segment(k - 1);
    const auto& s1 = p.segment(k);
    const double tau = s1.t - s0.t;
    EXPECT_NEAR(s0.q + s0.v * tau + 0.5 * s0.a * tau * tau, s1.q, 1e-12);
    EXPECT_NEAR(s0.v + s0.a * tau, s1.v, 1e-12);
  }
}

// Too short for the full rate: triangular, peak √(A·D), duration 2√(D/A).
TEST(MotionProfile, ShortMoveIsTriangular) {
  const double D = 1.0, r = 5.0, A = 1.0;
  const auto p = MotionProfile::move(0.0, 3.0, 0.0, -r, A, 3.0 - D);
  EXPECT_NEAR(p.rest_time(), 2.0 * std::sqrt(D / A), 1e-12);
  EXPECT_NEAR(p.rate(std::sqrt(D / A)), -std::sqrt(A * D), 1e-12);
  EXPECT_EQ(*p.rest_position(), 2.0);
}

TEST(MotionProfile, StopFromCruiseRunsOnRateSquaredOverTwoA) {
  const double r = 3.0, A = 1.5;
  const auto p = MotionProfile::move(0.0, 0.0, 0.0, r, MotionProfile::kInfinity, std::nullopt).stopped(4.0, A);
  EXPECT_NEAR(*p.rest_position(), 4.0 * r + r * r / (2.0 * A), 1e-12);
  EXPECT_NEAR(p.rest_time(), 4.0 + r / A, 1e-12);
  // A value inside the ramp: 12 + 3τ − 0.75τ² = 13, the smaller root τ = (3 − √6)/1.5.
  const double tau = (3.0 - std::sqrt(9.0 - 3.0)) / 1.5;
  EXPECT_NEAR(*p.time_of(13.0, 0.0), 4.0 + tau, 1e-12);
}
