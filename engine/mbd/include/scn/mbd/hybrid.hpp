#pragma once
// Hybrid dynamics (Featherstone, Rigid Body Dynamics Algorithms, §9.2): on the prescribed
// joints q̈ is known and the force is not; on the free joints the force τ is known and q̈ is
// not. One articulated-body sweep solves both, O(n):
//   free joint i:        I^a_i = I^A_i − U_i D_i⁻¹ U_iᵀ,  p^a_i = p^A_i + I^a_i c_i + U_i D_i⁻¹ u_i
//   prescribed joint i:  I^a_i = I^A_i,                   p^a_i = p^A_i + I^A_i (c_i + S_i q̈_i)
// (a prescribed joint passes the full inertia of its articulated body to the parent), then
// outwards a_i = X a_λ + c_i + S_i q̈_i with q̈_i = D_i⁻¹(u_i − U_iᵀ(X a_λ + c_i)) on the free
// joints and the force on the prescribed ones τ_i = S_iᵀ (I^A_i a_i + p^A_i).
// Units SI (N·m or N, rad/s² or m/s²); no allocation.
#include <scn/mbd/algorithms.hpp>

namespace scn::mbd {

/// After forward_kinematics with d.fext filled. `prescribed[i]` (one flag per joint, i.e. per
/// body) marks the joints whose accelerations are given in qdd_prescribed (size nv; entries
/// of free joints are ignored). tau (size nv) is the known generalized force on every
/// coordinate (inputs, damping, joint forces of elements).
/// Results: d.qdd (size nv) = the accelerations of all coordinates (prescribed ones copied);
/// d.tau (size nv) = the total generalized force on each coordinate: tau on the free ones,
/// and on the prescribed ones the force that makes q̈ what was prescribed, so that
/// aba(q, v, d.tau) reproduces d.qdd. The effort a drive adds is d.tau − tau.
/// With no joint prescribed this is ABA; with all prescribed it is RNEA.
void hybrid_dynamics_after_kinematics(const Model& m, Data& d, ConstVecRef tau, ConstVecRef qdd_prescribed,
                                      const char* prescribed);

/// forward_kinematics, then hybrid_dynamics_after_kinematics.
void hybrid_dynamics(const Model& m, Data& d, ConstVecRef q, ConstVecRef v, ConstVecRef tau,
                     ConstVecRef qdd_prescribed, const char* prescribed);

}  // namespace scn::mbd
