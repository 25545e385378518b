#include <scn/mbd/spatial.hpp>

#include <gtest/gtest.h>

#include "test_models.hpp"

using namespace scn::mbd;

TEST(Spatial, InertiaTransformEqualsDenseProduct) {
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {
    Transform X;
    X.E = scn::test::random_rotation(rng);
    X.r = scn::test::random_vec(rng, 2.0);
    const Mat3 I = Vec3(1.0, 2.0, 2.5).asDiagonal();
    const Mat6 M = spatial_inertia(3.0, scn::test::random_vec(rng), I);
    const Mat6 dense = X.motion_matrix().transpose() * M * X.motion_matrix();
    EXPECT_LT((transform_inertia_to_parent(X, M) - dense).norm(), 1e-12);
  }
}

TEST(Spatial, TransformsAreConsistent) {
  std::mt19937 rng(3);
  Transform A, B;
  A.E = scn::test::random_rotation(rng);
  A.r = scn::test::random_vec(rng);
  B.E = scn::test::random_rotation(rng);
  B.r = scn::test::random_vec(rng);
  Vec6 m, f;
  m << scn::test::random_vec(rng), scn::test::random_vec(rng);
  f << scn::test::random_vec(rng), scn::test::random_vec(rng);
  EXPECT_LT((A.inverse_motion(A.apply_motion(m)) - m).norm(), 1e-12);
  EXPECT_LT((A.inverse_force(A.apply_force(f)) - f).norm(), 1e-12);
  EXPECT_LT(((B * A).apply_motion(m) - B.apply_motion(A.apply_motion(m))).norm(), 1e-12);
  EXPECT_LT((A.inverse().apply_motion(m) - A.inverse_motion(m)).norm(), 1e-12);
  // Power is frame independent: (X m)·(X* f) = m·f.
  EXPECT_NEAR(A.apply_motion(m).dot(A.apply_force(f)), m.dot(f), 1e-12);
  // crf(v) = −crm(v)ᵀ.
  Vec6 n;
  n << scn::test::random_vec(rng), scn::test::random_vec(rng);
  EXPECT_NEAR(cross_force(m, f).dot(n), -f.dot(cross_motion(m, n)), 1e-12);
}
