#include <scn/mbd/algorithms.hpp>
#include <scn/mbd/hybrid.hpp>

#include <cmath>

namespace scn::mbd {

Data::Data(const Model& m)
    : X(m.num_bodies()), R(m.num_bodies(), Mat3::Identity()), p(m.num_bodies(), Vec3::Zero()),
      v(m.num_bodies(), Vec6::Zero()), a(m.num_bodies(), Vec6::Zero()), c(m.num_bodies(), Vec6::Zero()),
      pA(m.num_bodies(), Vec6::Zero()), f(m.num_bodies(), Vec6::Zero()), fext(m.num_bodies(), Vec6::Zero()),
      IA(m.num_bodies(), Mat6::Zero()), U(m.num_bodies(), Mat6::Zero()), Dinv(m.num_bodies(), Mat6::Zero()),
      I_added(m.num_bodies(), Mat6::Zero()), I(m.num_bodies(), Mat6::Zero()), u(m.num_bodies(), Vec6::Zero()), qdd(VecX::Zero(m.nv())), tau(VecX::Zero(m.nv())),
      M(MatX::Zero(m.nv(), m.nv())) {
  for (int i = 0; i < m.num_bodies(); ++i) I[i] = m.inertia(i);
}

namespace {

// Joint transform X_J(q): joint parent frame → child internal frame.
inline Transform joint_transform(JointType t, const double* q) {
  Transform X;
  switch (t) {
    case JointType::revolute:
      X.E = rot_z(q[0]).transpose();
      break;
    case JointType::prismatic:
      X.r = Vec3(0.0, 0.0, q[0]);
      break;
    case JointType::cylindrical:
      X.E = rot_z(q[0]).transpose();
      X.r = Vec3(0.0, 0.0, q[1]);
      break;
    case JointType::spherical:
      X.E = quat_to_matrix(q[0], q[1], q[2], q[3]).transpose();
      break;
    case JointType::free:
      X.E = quat_to_matrix(q[3], q[4], q[5], q[6]).transpose();
      X.r = Vec3(q[0], q[1], q[2]);
      break;
    case JointType::fixed:
      break;
  }
  return X;
}

// Inverse of a symmetric positive definite n×n block (n ≤ 6) into the top-left of out.
inline void invert_block(const Mat6& D, int n, Mat6& out) {
  switch (n) {
    case 2: out.topLeftCorner<2, 2>() = D.topLeftCorner<2, 2>().inverse(); break;
    case 3: out.topLeftCorner<3, 3>() = D.topLeftCorner<3, 3>().inverse(); break;
    case 6: {  // by 3×3 blocks and the Schur complement S = C − Bᵀ A⁻¹ B (all fixed-size)
      const Mat3 Ai = D.topLeftCorner<3, 3>().inverse();
      const Mat3 AiB = Ai * D.topRightCorner<3, 3>();
      const Mat3 Si = (D.bottomRightCorner<3, 3>() - D.bottomLeftCorner<3, 3>() * AiB).inverse();
      const Mat3 AiBSi = AiB * Si;
      out.topLeftCorner<3, 3>() = Ai + AiBSi * AiB.transpose();
      out.topRightCorner<3, 3>() = -AiBSi;
      out.bottomLeftCorner<3, 3>() = -AiBSi.transpose();
      out.bottomRightCorner<3, 3>() = Si;
      break;
    }
    default: break;
  }
}

}  // namespace

void forward_kinematics(const Model& m, Data& d, ConstVecRef q, ConstVecRef v) {
  const int n = m.num_bodies();
  // Values of body i − 1 kept in locals: along a chain the next body reads them at once, and a
  // round trip through memory would stall on store-to-load forwarding.
  Mat3 R_prev = Mat3::Identity();
  Vec3 p_prev = Vec3::Zero();
  Vec6 v_prev = Vec6::Zero();
  for (int i = 0; i < n; ++i) {
    const JointType t = m.joint_type(i);
    const int lam = m.parent(i);
    Transform& X = d.X[i];
    if (t == JointType::revolute) {
      // X = Rz(θ)ᵀ ∘ X_tree: rotate the rows of E_tree, r unchanged.
      const Transform& T = m.tree_transform(i);
      const double cq = std::cos(q(m.idx_q(i))), sq = std::sin(q(m.idx_q(i)));
      X.E.row(0) = cq * T.E.row(0) + sq * T.E.row(1);
      X.E.row(1) = cq * T.E.row(1) - sq * T.E.row(0);
      X.E.row(2) = T.E.row(2);
      X.r = T.r;
    } else {
      X = joint_transform(t, q.data() + m.idx_q(i)) * m.tree_transform(i);
    }
    Vec6 vJ = Vec6::Zero();
    int ns = 0;
    const int* cols = Model::subspace_columns(t, ns);
    const int iv = m.idx_v(i);
    for (int k = 0; k < ns; ++k) vJ(cols[k]) = v(iv + k);
    Mat3 R;
    Vec3 p;
    Vec6 vi;
    if (lam >= 0) {
      const bool chained = (lam == i - 1);
      const Mat3& Rl = chained ? R_prev : d.R[lam];
      const Vec3& pl = chained ? p_prev : d.p[lam];
      const Vec6& vl = chained ? v_prev : d.v[lam];
      R.noalias() = Rl * X.E.transpose();
      p = pl;
      p.noalias() += Rl * X.r;
      vi = X.apply_motion(vl) + vJ;
      d.c[i] = cross_motion(vi, vJ);
    } else {
      R = X.E.transpose();
      p = X.r;
      vi = vJ;
      d.c[i].setZero();  // v_i = v_J, so v_i × v_J = 0
    }
    d.R[i] = R;
    d.p[i] = p;
    d.v[i] = vi;
    R_prev = R;
    p_prev = p;
    v_prev = vi;
  }
}

namespace {

// The articulated-body sweep of ABA (kHybrid = false) and of hybrid dynamics (kHybrid = true,
// hybrid.hpp): one code for both; the prescribed-joint branches exist only in the hybrid one.
template <bool kHybrid>
void articulated_sweep(const Model& m, Data& d, ConstVecRef tau, ConstVecRef qdd_prescribed, const char* prescribed) {
  const int n = m.num_bodies();
  for (int i = 0; i < n; ++i) {
    d.IA[i] = d.I[i];  // the body's inertia plus any added inertia
    const Vec6 h = d.I[i] * d.v[i];
    d.pA[i] = cross_force(d.v[i], h) - d.fext[i];
  }
  // Articulated inertia and bias handed from body i + 1 to body i along a chain. The sweep
  // works in place on d.IA[i], d.pA[i] (written in the loop above, long before) and avoids
  // whole-matrix temporaries, whose copies stall on store-to-load forwarding.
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
    // After this block IA, pA hold Ia = IA − U D⁻¹ Uᵀ and pa = pA + Ia c + U D⁻¹ u; a
    // prescribed joint keeps Ia = IA and pa = pA + IA (c + S q̈). U = I^A S and u = τ − Sᵀ p^A
    // are kept for the outward sweep on both kinds of joint.
    if (kHybrid && prescribed[i]) {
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
      invert_block(D, ns, d.Dinv[i]);
      for (int a = 0; a < ns; ++a) d.u[i](a) = tau(iv + a) - pA(cols[a]);
      if (pass_up) {
        Mat6 UD = Mat6::Zero();
        UD.leftCols(ns).noalias() = U.leftCols(ns) * d.Dinv[i].topLeftCorner(ns, ns);
        IA.noalias() -= UD.leftCols(ns) * U.leftCols(ns).transpose();
        pA.noalias() += IA * d.c[i];
        pA.noalias() += UD.leftCols(ns) * d.u[i].head(ns);
      }
    } else if (pass_up) {  // fixed joint: the whole articulated body passes to the parent
      pA.noalias() += IA * d.c[i];
    }
    if (pass_up) {
      const Transform& X = d.X[i];
      if (lam == i - 1 && m.single_child_next(lam)) {
        if (t == JointType::revolute && m.tree_translation_only(i)) {
          // X.E = Rz(θ)ᵀ here, so (cos θ, sin θ) = (E00, E01).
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
    if (kHybrid && prescribed[i]) {
      for (int a = 0; a < ns; ++a) {
        d.qdd(iv + a) = qdd_prescribed(iv + a);
        ap(cols[a]) += qdd_prescribed(iv + a);
      }
      // τ = Sᵀ(I^A a + p^A) = Uᵀ a − u + τ_known.
      for (int a = 0; a < ns; ++a) d.tau(iv + a) = d.U[i].col(a).dot(ap) - d.u[i](a) + tau(iv + a);
    } else if (ns == 1) {
      const double qdd = d.Dinv[i](0, 0) * (d.u[i](0) - d.U[i].col(0).dot(ap));
      d.qdd(iv) = qdd;
      if (kHybrid) d.tau(iv) = tau(iv);
      ap(cols[0]) += qdd;
    } else if (ns > 1) {
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> rhs = d.u[i].head(ns);
      rhs.noalias() -= d.U[i].leftCols(ns).transpose() * ap;
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> qdd(ns);
      qdd.noalias() = d.Dinv[i].topLeftCorner(ns, ns) * rhs;
      for (int a = 0; a < ns; ++a) {
        d.qdd(iv + a) = qdd(a);
        if (kHybrid) d.tau(iv + a) = tau(iv + a);
        ap(cols[a]) += qdd(a);
      }
    }
    d.a[i] = ap;
    a_prev = ap;
  }
}

}  // namespace

void aba_after_kinematics(const Model& m, Data& d, ConstVecRef tau) {
  articulated_sweep<false>(m, d, tau, tau, nullptr);
}

void hybrid_dynamics_after_kinematics(const Model& m, Data& d, ConstVecRef tau, ConstVecRef qdd_prescribed,
                                      const char* prescribed) {
  articulated_sweep<true>(m, d, tau, qdd_prescribed, prescribed);
}

void hybrid_dynamics(const Model& m, Data& d, ConstVecRef q, ConstVecRef v, ConstVecRef tau,
                     ConstVecRef qdd_prescribed, const char* prescribed) {
  forward_kinematics(m, d, q, v);
  hybrid_dynamics_after_kinematics(m, d, tau, qdd_prescribed, prescribed);
}

void aba(const Model& m, Data& d, ConstVecRef q, ConstVecRef v, ConstVecRef tau) {
  forward_kinematics(m, d, q, v);
  aba_after_kinematics(m, d, tau);
}

void rnea(const Model& m, Data& d, ConstVecRef q, ConstVecRef v, ConstVecRef qdd) {
  forward_kinematics(m, d, q, v);
  const int n = m.num_bodies();
  for (int i = 0; i < n; ++i) {
    int ns = 0;
    const int* cols = Model::subspace_columns(m.joint_type(i), ns);
    const int lam = m.parent(i);
    Vec6 ai = (lam >= 0) ? Vec6(d.X[i].apply_motion(d.a[lam]) + d.c[i]) : d.c[i];
    for (int k = 0; k < ns; ++k) ai(cols[k]) += qdd(m.idx_v(i) + k);
    d.a[i] = ai;
    const Vec6 h = d.I[i] * d.v[i];
    d.f[i] = d.I[i] * ai + cross_force(d.v[i], h) - d.fext[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    int ns = 0;
    const int* cols = Model::subspace_columns(m.joint_type(i), ns);
    for (int k = 0; k < ns; ++k) d.tau(m.idx_v(i) + k) = d.f[i](cols[k]);
    if (m.parent(i) >= 0) d.f[m.parent(i)] += d.X[i].inverse_force(d.f[i]);
  }
}

void crba(const Model& m, Data& d, ConstVecRef q) {
  const int n = m.num_bodies();
  for (int i = 0; i < n; ++i) {
    d.X[i] = joint_transform(m.joint_type(i), q.data() + m.idx_q(i)) * m.tree_transform(i);
    d.IA[i] = d.I[i];  // composite inertia storage
  }
  for (int i = n - 1; i >= 0; --i)
    if (m.parent(i) >= 0) d.IA[m.parent(i)] += transform_inertia_to_parent(d.X[i], d.IA[i]);
  d.M.setZero();
  for (int i = 0; i < n; ++i) {
    int ns = 0;
    const int* cols = Model::subspace_columns(m.joint_type(i), ns);
    for (int k = 0; k < ns; ++k) {
      const int col = m.idx_v(i) + k;
      Vec6 F = d.IA[i].col(cols[k]);
      for (int r = 0; r < ns; ++r) d.M(m.idx_v(i) + r, col) = F(cols[r]);
      int j = i;
      while (m.parent(j) >= 0) {
        F = d.X[j].inverse_force(F);
        j = m.parent(j);
        int nsj = 0;
        const int* cj = Model::subspace_columns(m.joint_type(j), nsj);
        for (int r = 0; r < nsj; ++r) {
          d.M(m.idx_v(j) + r, col) = F(cj[r]);
          d.M(col, m.idx_v(j) + r) = F(cj[r]);
        }
      }
    }
  }
}

double kinetic_energy(const Model& m, const Data& d) {
  double T = 0.0;
  for (int i = 0; i < m.num_bodies(); ++i) T += 0.5 * d.v[i].dot(d.I[i] * d.v[i]);
  return T;
}

double potential_energy(const Model& m, const Data& d, const Vec3& gravity) {
  double V = 0.0;
  for (int i = 0; i < m.num_bodies(); ++i) V -= m.mass(i) * gravity.dot(d.p[i] + d.R[i] * m.com_internal(i));
  return V;
}

Vec6 world_momentum(const Model& m, const Data& d) {
  Vec6 h = Vec6::Zero();
  for (int i = 0; i < m.num_bodies(); ++i) {
    Transform world_to_body;
    world_to_body.E = d.R[i].transpose();
    world_to_body.r = d.p[i];
    h += world_to_body.inverse_force(d.I[i] * d.v[i]);
  }
  return h;
}

Mat3 body_rotation(const Model& m, const Data& d, int i) {
  return d.R[i] * m.internal_in_user(i).rotation.transpose();
}

Vec3 body_origin(const Model& m, const Data& d, int i) {
  return point_position(m, d, i, Vec3::Zero());
}

Vec3 point_position(const Model& m, const Data& d, int i, const Vec3& p_user) {
  return d.p[i] + d.R[i] * m.to_internal(i, p_user);
}

Vec3 point_velocity(const Model& m, const Data& d, int i, const Vec3& p_user) {
  const Vec3 x = m.to_internal(i, p_user);
  const Vec3 w = d.v[i].head<3>();
  return d.R[i] * (d.v[i].tail<3>() + w.cross(x));
}

Vec3 point_acceleration(const Model& m, const Data& d, int i, const Vec3& p_user) {
  const Vec3 x = m.to_internal(i, p_user);
  const Vec3 w = d.v[i].head<3>();
  const Vec3 vx = d.v[i].tail<3>() + w.cross(x);
  const Vec3 ax = d.a[i].tail<3>() + d.a[i].head<3>().cross(x);
  return d.R[i] * (ax + w.cross(vx));
}

Vec3 angular_velocity_world(const Model&, const Data& d, int i) { return d.R[i] * d.v[i].head<3>(); }

Vec3 euler_zyx(const Mat3& R) {
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  return Vec3(std::atan2(R(2, 1), R(2, 2)), std::asin(s), std::atan2(R(1, 0), R(0, 0)));
}

Mat3 rotation_from_euler_zyx(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

namespace {

inline void quat_rate(const double* q, const double* w, double* qd) {
  qd[0] = -0.5 * (q[1] * w[0] + q[2] * w[1] + q[3] * w[2]);
  qd[1] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
  qd[2] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
  qd[3] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
}

inline void quat_integrate(const double* q, const double* dw, double* out) {
  const Eigen::Quaterniond q0(q[0], q[1], q[2], q[3]);
  const Vec3 d(dw[0], dw[1], dw[2]);
  const double angle = d.norm();
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  if (angle > 1e-300) dq = Eigen::Quaterniond(Eigen::AngleAxisd(angle, d / angle));
  Eigen::Quaterniond r = q0 * dq;
  r.normalize();
  out[0] = r.w(); out[1] = r.x(); out[2] = r.y(); out[3] = r.z();
}

}  // namespace

void qdot_from_v(const Model& m, ConstVecRef q, ConstVecRef v, VecRef qdot) {
  for (int i = 0; i < m.num_bodies(); ++i) {
    const int iq = m.idx_q(i), iv = m.idx_v(i);
    switch (m.joint_type(i)) {
      case JointType::revolute:
      case JointType::prismatic: qdot(iq) = v(iv); break;
      case JointType::cylindrical: qdot(iq) = v(iv); qdot(iq + 1) = v(iv + 1); break;
      case JointType::spherical: quat_rate(q.data() + iq, v.data() + iv, qdot.data() + iq); break;
      case JointType::free: {
        const Mat3 R = quat_to_matrix(q(iq + 3), q(iq + 4), q(iq + 5), q(iq + 6));
        qdot.segment<3>(iq).noalias() = R * v.segment<3>(iv + 3);
        quat_rate(q.data() + iq + 3, v.data() + iv, qdot.data() + iq + 3);
        break;
      }
      case JointType::fixed: break;
    }
  }
}

void integrate(const Model& m, ConstVecRef q, ConstVecRef dv, VecRef q_out) {
  for (int i = 0; i < m.num_bodies(); ++i) {
    const int iq = m.idx_q(i), iv = m.idx_v(i);
    switch (m.joint_type(i)) {
      case JointType::revolute:
      case JointType::prismatic: q_out(iq) = q(iq) + dv(iv); break;
      case JointType::cylindrical: q_out(iq) = q(iq) + dv(iv); q_out(iq + 1) = q(iq + 1) + dv(iv + 1); break;
      case JointType::spherical: quat_integrate(q.data() + iq, dv.data() + iv, q_out.data() + iq); break;
      case JointType::free: {
        const Mat3 R = quat_to_matrix(q(iq + 3), q(iq + 4), q(iq + 5), q(iq + 6));
        const Vec3 p = q.segment<3>(iq) + R * dv.segment<3>(iv + 3);
        q_out.segment<3>(iq) = p;
        quat_integrate(q.data() + iq + 3, dv.data() + iv, q_out.data() + iq + 3);
        break;
      }
      case JointType::fixed: break;
    }
  }
}

void normalize(const Model& m, VecRef q) {
  for (int i = 0; i < m.num_bodies(); ++i) {
    int o = -1;
    if (m.joint_type(i) == JointType::spherical) o = m.idx_q(i);
    if (m.joint_type(i) == JointType::free) o = m.idx_q(i) + 3;
    if (o >= 0) q.segment<4>(o).normalize();
  }
}

}  // namespace scn::mbd
