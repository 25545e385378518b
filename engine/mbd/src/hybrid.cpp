#include <scn/mbd/hybrid.hpp>

namespace scn::mbd {

namespace {

inline void invert_spd_block(const Mat6& D, int n, Mat6& out) {
  switch (n) {
    case 2: out.topLeftCorner<2, 2>() = D.topLeftCorner<2, 2>().inverse(); break;
    case 3: out.topLeftCorner<3, 3>() = D.topLeftCorner<3, 3>().inverse(); break;
    case 6: out = D.ldlt().solve(Mat6::Identity()); break;
    default: break;
  }
}

}  // namespace

// The sweep mirrors aba_after_kinematics (same in-place updates and chain carry) with one
// branch per joint on whether it is prescribed.
void hybrid_dynamics_after_kinematics(const Model& m, Data& d, ConstVecRef tau, ConstVecRef qdd_prescribed,
                                      const char* prescribed) {
  const int n = m.num_bodies();
  for (int i = 0; i < n; ++i) {
    d.IA[i] = d.I[i];  // the body's inertia plus any added inertia
    const Vec6 h = d.I[i] * d.v[i];
    d.pA[i] = cross_force(d.v[i], h) - d.fext[i];
  }
  Mat6 carry_I = Mat6::Zero();
  Vec6 carry_p = Vec6::Zero();
  bool carry = false;
  for (int i = n - 1; i >= 0; --i) {
    const JointType t = m.joint_type(i);
    const int lam = m.parent(i);
    const int iv = m.idx_v(i);
    int ns = 0;
    const int* cols = Model::subspace_columns(t, ns);
    Mat6& IA = d.IA[i];
    Vec6& pA = d.pA[i];
    if (carry) {
      IA += carry_I;
      pA += carry_p;
      carry = false;
    }
    const bool pass_up = lam >= 0;
    // U = I^A S and u = τ − Sᵀ p^A are kept for the outward sweep on both kinds of joint.
    if (prescribed[i]) {
      for (int a = 0; a < ns; ++a) {
        d.U[i].col(a) = IA.col(cols[a]);
        d.u[i](a) = tau(iv + a) - pA(cols[a]);
      }
      if (pass_up) {
        pA.noalias() += IA * d.c[i];
        for (int a = 0; a < ns; ++a) pA += d.U[i].col(a) * qdd_prescribed(iv + a);
      }
    } else if (ns == 1) {
      const int k = cols[0];
      const Vec6 U = IA.col(k);
      const double Dinv = 1.0 / U(k);
      const double u = tau(iv) - pA(k);
      d.U[i].col(0) = U;
      d.Dinv[i](0, 0) = Dinv;
      d.u[i](0) = u;
      if (pass_up) {
        IA.noalias() -= (U * Dinv) * U.transpose();
        pA.noalias() += IA * d.c[i];
        pA += U * (Dinv * u);
      }
    } else if (ns > 1) {
      Mat6& U = d.U[i];
      Mat6 D = Mat6::Zero();
      for (int a = 0; a < ns; ++a) U.col(a) = IA.col(cols[a]);
      for (int a = 0; a < ns; ++a)
        for (int b = 0; b < ns; ++b) D(a, b) = U(cols[a], b);
      invert_spd_block(D, ns, d.Dinv[i]);
      for (int a = 0; a < ns; ++a) d.u[i](a) = tau(iv + a) - pA(cols[a]);
      if (pass_up) {
        Mat6 UD = Mat6::Zero();
        UD.leftCols(ns).noalias() = U.leftCols(ns) * d.Dinv[i].topLeftCorner(ns, ns);
        IA.noalias() -= UD.leftCols(ns) * U.leftCols(ns).transpose();
        pA.noalias() += IA * d.c[i];
        pA.noalias() += UD.leftCols(ns) * d.u[i].head(ns);
      }
    } else if (pass_up) {  // fixed joint
      pA.noalias() += IA * d.c[i];
    }
    if (pass_up) {
      const Transform& X = d.X[i];
      if (lam == i - 1 && m.single_child_next(lam)) {
        if (t == JointType::revolute && m.tree_translation_only(i)) {
          transform_inertia_revolute(X.E(0, 0), X.E(0, 1), X.r, IA, carry_I);
        } else {
          carry_I = transform_inertia_to_parent(X, IA);
        }
        carry_p = X.inverse_force(pA);
        carry = true;
      } else {
        d.IA[lam] += transform_inertia_to_parent(X, IA);
        d.pA[lam] += X.inverse_force(pA);
      }
    }
  }
  Vec6 a_prev = Vec6::Zero();
  for (int i = 0; i < n; ++i) {
    const JointType t = m.joint_type(i);
    const int lam = m.parent(i);
    const int iv = m.idx_v(i);
    int ns = 0;
    const int* cols = Model::subspace_columns(t, ns);
    Vec6 ap = d.c[i];
    if (lam >= 0) ap += d.X[i].apply_motion(lam == i - 1 ? a_prev : d.a[lam]);
    if (prescribed[i]) {
      for (int a = 0; a < ns; ++a) {
        d.qdd(iv + a) = qdd_prescribed(iv + a);
        ap(cols[a]) += qdd_prescribed(iv + a);
      }
      // τ = Sᵀ(I^A a + p^A) = Uᵀ a − u + τ_known.
      for (int a = 0; a < ns; ++a) d.tau(iv + a) = d.U[i].col(a).dot(ap) - d.u[i](a) + tau(iv + a);
    } else if (ns == 1) {
      const double qdd = d.Dinv[i](0, 0) * (d.u[i](0) - d.U[i].col(0).dot(ap));
      d.qdd(iv) = qdd;
      d.tau(iv) = tau(iv);
      ap(cols[0]) += qdd;
    } else if (ns > 1) {
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> rhs = d.u[i].head(ns);
      rhs.noalias() -= d.U[i].leftCols(ns).transpose() * ap;
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> qdd(ns);
      qdd.noalias() = d.Dinv[i].topLeftCorner(ns, ns) * rhs;
      for (int a = 0; a < ns; ++a) {
        d.qdd(iv + a) = qdd(a);
        d.tau(iv + a) = tau(iv + a);
        ap(cols[a]) += qdd(a);
      }
    }
    d.a[i] = ap;
    a_prev = ap;
  }
}

void hybrid_dynamics(const Model& m, Data& d, ConstVecRef q, ConstVecRef v, ConstVecRef tau,
                     ConstVecRef qdd_prescribed, const char* prescribed) {
  forward_kinematics(m, d, q, v);
  hybrid_dynamics_after_kinematics(m, d, tau, qdd_prescribed, prescribed);
}

}  // namespace scn::mbd
