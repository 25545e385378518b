#pragma once
// Spatial (6D) algebra after Featherstone, "Rigid Body Dynamics Algorithms" (2008), ch. 2.
//
// Motion vectors m = [ω; v] (rad/s; m/s) and force vectors f = [n; f] (N·m; N), angular part
// first, both expressed in a stated frame and taken about that frame's origin.
// A Plücker transform X = B_X_A maps motion coordinates of frame A to frame B:
//   X m = [E ω; E (v − r × ω)],   X* f = [E (n − r × f); E f]
// where E rotates A coordinates into B coordinates and r is B's origin in A coordinates (m).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace scn::mbd {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Skew matrix: skew(a) b = a × b.
inline Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Motion cross product m × n (Featherstone crm(m) n).
inline Vec6 cross_motion(const Vec6& m, const Vec6& n) {
  const Vec3 w = m.head<3>(), v = m.tail<3>(), nw = n.head<3>(), nv = n.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(nw);
  out.tail<3>() = w.cross(nv) + v.cross(nw);
  return out;
}

/// Force cross product m ×* f (Featherstone crf(m) f).
inline Vec6 cross_force(const Vec6& m, const Vec6& f) {
  const Vec3 w = m.head<3>(), v = m.tail<3>(), n = f.head<3>(), ff = f.tail<3>();
  Vec6 out;
  out.head<3>() = w.cross(n) + v.cross(ff);
  out.tail<3>() = w.cross(ff);
  return out;
}

/// Plücker transform B_X_A stored as (E, r); see the header comment.
struct Transform {
  Mat3 E = Mat3::Identity();
  Vec3 r = Vec3::Zero();

  static Transform identity() { return {}; }

  /// X m: motion from A to B coordinates.
  Vec6 apply_motion(const Vec6& m) const {
    Vec6 out;
    out.head<3>().noalias() = E * m.head<3>();
    out.tail<3>().noalias() = E * (m.tail<3>() - r.cross(m.head<3>()));
    return out;
  }
  /// X* f: force from A to B coordinates.
  Vec6 apply_force(const Vec6& f) const {
    Vec6 out;
    out.head<3>().noalias() = E * (f.head<3>() - r.cross(f.tail<3>()));
    out.tail<3>().noalias() = E * f.tail<3>();
    return out;
  }
  /// X⁻¹ m: motion from B back to A coordinates.
  Vec6 inverse_motion(const Vec6& m) const {
    Vec6 out;
    out.head<3>().noalias() = E.transpose() * m.head<3>();
    out.tail<3>().noalias() = E.transpose() * m.tail<3>();
    out.tail<3>() += r.cross(out.head<3>());
    return out;
  }
  /// Xᵀ f = (X*)⁻¹ f: force from B back to A coordinates.
  Vec6 inverse_force(const Vec6& f) const {
    Vec6 out;
    out.tail<3>().noalias() = E.transpose() * f.tail<3>();
    out.head<3>().noalias() = E.transpose() * f.head<3>();
    out.head<3>() += r.cross(out.tail<3>());
    return out;
  }
  /// (C_X_B) ∘ (B_X_A) = C_X_A, with *this = C_X_B.
  Transform operator*(const Transform& b_from_a) const {
    Transform out;
    out.E.noalias() = E * b_from_a.E;
    out.r = b_from_a.r;
    out.r.noalias() += b_from_a.E.transpose() * r;
    return out;
  }
  Transform inverse() const {
    Transform out;
    out.E = E.transpose();
    out.r.noalias() = -(E * r);
    return out;
  }
  /// Dense 6×6 motion matrix (for tests and the mass matrix).
  Mat6 motion_matrix() const {
    Mat6 X = Mat6::Zero();
    X.topLeftCorner<3, 3>() = E;
    X.bottomRightCorner<3, 3>() = E;
    X.bottomLeftCorner<3, 3>().noalias() = -E * skew(r);
    return X;
  }
};

/// Spatial inertia of a rigid body about a frame origin, in that frame:
///   I = [Ī + m ĉĉᵀ, m ĉ; m ĉᵀ, m 1]   (ĉ = skew(c), Ī about the centre of mass, kg·m²).
inline Mat6 spatial_inertia(double mass, const Vec3& com, const Mat3& inertia_com) {
  Mat6 I;
  const Mat3 c = skew(com);
  I.topLeftCorner<3, 3>() = inertia_com + mass * c * c.transpose();
  I.topRightCorner<3, 3>() = mass * c;
  I.bottomLeftCorner<3, 3>() = mass * c.transpose();
  I.bottomRightCorner<3, 3>() = mass * Mat3::Identity();
  return I;
}

/// The translated inertia [A − B r̂ + r̂ Tᵀ, T; Tᵀ, C], T = B + r̂C, from the rotated blocks
/// of N = [A B; Bᵀ C] (A, C symmetric): the translation half of the transforms below.
[[gnu::always_inline]] inline void translate_inertia_blocks(const Mat3& A, const Mat3& B, const Mat3& C, const Vec3& r,
                                                            Mat6& out) {
  // T = B + r̂ C (column-wise r × c_j).
  Mat3 T;
  for (int j = 0; j < 3; ++j) T.col(j) = B.col(j) + r.cross(C.col(j));
  // A − B r̂: row i of B r̂ is (b_i × r)ᵀ.  r̂ Tᵀ: column j is r × (row j of T)ᵀ.
  Mat3 TL;
  for (int i = 0; i < 3; ++i) TL.row(i) = A.row(i) - B.row(i).cross(r.transpose());
  for (int j = 0; j < 3; ++j) TL.col(j) += r.cross(T.row(j).transpose());
  out.topLeftCorner<3, 3>() = TL;
  out.topRightCorner<3, 3>() = T;
  out.bottomLeftCorner<3, 3>() = T.transpose();
  out.bottomRightCorner<3, 3>() = C;
}

/// Xᵀ M X for a symmetric 6×6 M (articulated or composite inertia carried from child B to
/// parent A), with X = B_X_A. Block form X = diag(E, E)·[1 0; −r̂ 1]; with N = [A B; Bᵀ C] the
/// rotated blocks (A, C symmetric) and T = B + r̂C the result is [A − B r̂ + r̂ Tᵀ, T; Tᵀ, C].
inline Mat6 transform_inertia_to_parent(const Transform& X, const Mat6& M) {
  const Mat3& E = X.E;
  const Vec3& r = X.r;
  Mat3 Y;
  Y.noalias() = M.topLeftCorner<3, 3>() * E;
  Mat3 A;
  A.noalias() = E.transpose() * Y;
  Y.noalias() = M.topRightCorner<3, 3>() * E;
  Mat3 B;
  B.noalias() = E.transpose() * Y;
  Y.noalias() = M.bottomRightCorner<3, 3>() * E;
  Mat3 C;
  C.noalias() = E.transpose() * Y;
  Mat6 out;
  translate_inertia_blocks(A, B, C, r, out);
  return out;
}

/// Rz(a) N Rz(a)ᵀ for a 3×3 block, with c = cos a, s = sin a (only rows/columns 0, 1 mix).
[[gnu::always_inline]] inline Mat3 rotate_about_z(const Mat3& N, double c, double s) {
  Mat3 P;
  P.row(0) = c * N.row(0) - s * N.row(1);
  P.row(1) = s * N.row(0) + c * N.row(1);
  P.row(2) = N.row(2);
  Mat3 Q;
  Q.col(0) = c * P.col(0) - s * P.col(1);
  Q.col(1) = s * P.col(0) + c * P.col(1);
  Q.col(2) = P.col(2);
  return Q;
}

/// Xᵀ M X for X = X_J ∘ X_T with X_J a rotation by angle a about z (E_J = Rz(a)ᵀ) and X_T a
/// pure translation r (E_T = 1): the revolute-joint case of transform_inertia_to_parent,
/// rotating each block about z instead of by a full 3×3 rotation. Writes into out (≠ M).
inline void transform_inertia_revolute(double c, double s, const Vec3& r, const Mat6& M,
                                                             Mat6& out) {
  const Mat3 A = rotate_about_z(M.topLeftCorner<3, 3>(), c, s);
  const Mat3 B = rotate_about_z(M.topRightCorner<3, 3>(), c, s);
  const Mat3 C = rotate_about_z(M.bottomRightCorner<3, 3>(), c, s);
  translate_inertia_blocks(A, B, C, r, out);
}

/// Rotation about z by angle a (rad), active: maps child coordinates to parent coordinates.
inline Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

/// Rotation matrix of a unit quaternion stored as (w, x, y, z), Hamilton convention.
inline Mat3 quat_to_matrix(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z).toRotationMatrix();
}

}  // namespace scn::mbd
