#pragma once
// Rigid-body algorithms on (const Model&, Data&). All vectors in SI; spatial quantities in the
// internal body frames (see model.hpp), world quantities in the ground frame.
// None of these functions allocates: Data is sized once by its constructor.
#include <scn/mbd/model.hpp>

#include <vector>

namespace scn::mbd {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using ConstVecRef = Eigen::Ref<const VecX>;
using VecRef = Eigen::Ref<VecX>;

/// Mutable workspace for one Model: kinematics, ABA/RNEA/CRBA intermediates, results.
struct Data final {
  explicit Data(const Model& model);

  std::vector<Transform> X;       ///< parent internal → body internal (λ_X_i), from q
  std::vector<Mat3> R;            ///< world-from-body rotation
  std::vector<Vec3> p;            ///< body-frame origin in world (m)
  std::vector<Vec6, Eigen::aligned_allocator<Vec6>> v, a, c, pA, f, fext;
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> IA, U, Dinv;
  /// Constant added spatial inertia per body, internal frame (World::add_body_inertia; the
  /// added mass A∞ of a floating body), and the inertia every algorithm here uses,
  /// I[i] = Model::inertia(i) + I_added[i].
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> I_added, I;
  std::vector<Vec6, Eigen::aligned_allocator<Vec6>> u;
  VecX qdd;                       ///< accelerations from aba (nv)
  VecX tau;                       ///< torques from rnea (nv)
  MatX M;                         ///< mass matrix from crba (nv × nv), full symmetric
};

/// Joint transforms, body poses and velocities: (q, v) => (X, R, p, v, c). c_i = v_i × v_J.
void forward_kinematics(const Model& m, Data& d, ConstVecRef q, ConstVecRef v);

/// Articulated-body forward dynamics, O(n): M(q) q̈ = τ − C(q, v) + Σ Jᵀ fext, with
/// d.fext[i] the external spatial force on body i in its internal frame (N·m, N), set by the
/// caller (the World fills it from its force elements). Result in d.qdd and d.a.
void aba(const Model& m, Data& d, ConstVecRef q, ConstVecRef v, ConstVecRef tau);
/// Passes 2–3 only, after forward_kinematics with the same (q, v) and d.fext filled.
void aba_after_kinematics(const Model& m, Data& d, ConstVecRef tau);

/// Recursive Newton–Euler inverse dynamics: τ = M(q) q̈ + C(q, v) − Σ Jᵀ fext, with d.fext.
/// Result in d.tau.
void rnea(const Model& m, Data& d, ConstVecRef q, ConstVecRef v, ConstVecRef qdd);

/// Composite-rigid-body joint-space mass matrix M(q) into d.M (kg, kg·m, kg·m²).
void crba(const Model& m, Data& d, ConstVecRef q);

/// Kinetic energy ½ Σ v_iᵀ I_i v_i (J), after forward_kinematics; I_i includes added inertia.
double kinetic_energy(const Model& m, const Data& d);
/// Gravitational potential energy −Σ m_i g·c_i (J), after forward_kinematics; g in m/s².
double potential_energy(const Model& m, const Data& d, const Vec3& gravity);
/// Total spatial momentum about the world origin in world coordinates [L; P] (kg·m²/s; kg·m/s).
Vec6 world_momentum(const Model& m, const Data& d);

/// Pose of body i's user frame: world-from-body rotation and origin, after forward_kinematics.
Mat3 body_rotation(const Model& m, const Data& d, int i);
Vec3 body_origin(const Model& m, const Data& d, int i);
/// Body-fixed point (given in body i's user frame): world position (m), velocity (m/s) and,
/// after aba, acceleration (m/s²).
Vec3 point_position(const Model& m, const Data& d, int i, const Vec3& p_user);
Vec3 point_velocity(const Model& m, const Data& d, int i, const Vec3& p_user);
Vec3 point_acceleration(const Model& m, const Data& d, int i, const Vec3& p_user);
/// Angular velocity of body i in world coordinates (rad/s).
Vec3 angular_velocity_world(const Model& m, const Data& d, int i);

/// Euler angles (roll φ, pitch θ, yaw ψ) in rad of a rotation R = Rz(ψ)·Ry(θ)·Rx(φ)
/// (intrinsic z-y′-x″, the ship convention); θ in [−π/2, π/2], φ, ψ in (−π, π].
Vec3 euler_zyx(const Mat3& R);
/// Rotation from (roll, pitch, yaw): Rz(ψ)·Ry(θ)·Rx(φ).
Mat3 rotation_from_euler_zyx(const Vec3& roll_pitch_yaw);

/// q̇ from v (the kinematic map G(q)): for quaternions q̇ = ½ q ⊗ (0, ω), free-joint ṗ = R v_o.
void qdot_from_v(const Model& m, ConstVecRef q, ConstVecRef v, VecRef qdot);
/// q ⊕ dv on the configuration manifold: exact rotation exp for quaternions,
/// p += R(q)·dv_o for the free joint; unit quaternions are preserved.
void integrate(const Model& m, ConstVecRef q, ConstVecRef dv, VecRef q_out);
/// Re-normalises every quaternion in q.
void normalize(const Model& m, VecRef q);

}  // namespace scn::mbd
