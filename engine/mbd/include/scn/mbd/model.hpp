#pragma once
// Multibody model: an immutable tree of rigid bodies connected by joints, built and validated
// from plain data (MultibodySpec). Units SI: m, kg, kg·m², rad, N, N·m.
//
// Frames. Every body has a user frame (the frame its BodySpec and attachment points are given
// in). Every joint has a parent frame (fixed in the parent body, or in the world for a root)
// and a child frame (fixed in the child body); the joint moves the child frame relative to the
// parent frame. Internally each body is expressed in its child joint frame, re-oriented so
// that the joint axis is +z; algorithms use these internal frames, public accessors convert.
//
// Generalized coordinates per joint (q: nq entries, v: nv entries):
//   revolute    q = θ (rad)                   v = θ̇             about the axis
//   prismatic   q = d (m)                     v = ḋ             along the axis
//   cylindrical q = (θ, d)                    v = (θ̇, ḋ)        same axis
//   spherical   q = (qw, qx, qy, qz)          v = ω (body frame, rad/s)
//   free        q = (x, y, z, qw, qx, qy, qz) v = (ω, v_o) in the child frame
//   fixed       nothing
// Quaternions are unit, Hamilton, active: they rotate child-frame coordinates into the parent
// joint frame. For a free joint (x, y, z) is the child-frame origin in the parent joint frame
// and v_o the velocity of that origin expressed in the child frame.
#include <scn/mbd/spatial.hpp>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace scn::mbd {

/// Thrown for an invalid model description; the message names the body or joint.
class ModelError final : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

enum class JointType { revolute, prismatic, cylindrical, spherical, free, fixed };

/// Name of a joint type as used in messages ("revolute", ...).
const char* to_string(JointType type);

/// A rigid placement: position (m) and rotation (child-to-parent coordinates).
struct Placement {
  Vec3 position = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
};

/// A body's shape (drawing, clearance, and the hull or windage a module takes from it).
struct Shape {
  enum class Kind { none, box, cylinder, sphere } kind = Kind::none;
  Vec3 size = Vec3::Zero();  ///< box: full extents; cylinder: (radius, length, -); sphere: (radius, -, -)
  Vec3 centre = Vec3::Zero();  ///< its centre in the body's user frame (the language's shape_centre)
};

struct BodySpec {
  std::string name;
  double mass = 0.0;                        ///< kg, > 0
  Vec3 com = Vec3::Zero();                  ///< centre of mass in the body's user frame (m)
  Mat3 inertia = Mat3::Zero();              ///< about the centre of mass, user-frame axes (kg·m²)
  Shape shape;
};

struct JointSpec {
  std::string name;
  JointType type = JointType::revolute;
  std::string parent;                       ///< parent body name; "" or "world" for the ground
  std::string child;                        ///< child body name
  Placement parent_frame;                   ///< joint frame in the parent's user frame (or world)
  Placement child_frame;                    ///< joint frame in the child's user frame
  Vec3 axis = Vec3::UnitZ();                ///< in the joint frame; revolute, prismatic, cylindrical
  double lower = -std::numeric_limits<double>::infinity();  ///< position limits (rad or m)
  double upper = std::numeric_limits<double>::infinity();
  double damping = 0.0;                     ///< viscous, τ = −damping·v (N·m·s/rad or N·s/m)
  /// Drive capacities: |effort| (N·m revolute, N prismatic) and |rate| (rad/s or m/s), > 0.
  double max_effort = std::numeric_limits<double>::infinity();
  double max_rate = std::numeric_limits<double>::infinity();
};

struct MultibodySpec {
  std::string name;
  std::vector<BodySpec> bodies;
  std::vector<JointSpec> joints;            ///< exactly one joint per body (its inboard joint)
};

/// Immutable, validated tree. Bodies are stored parents-first; body i's inboard joint is joint i.
class Model final {
 public:
  /// Builds and validates; throws ModelError naming the offending body or joint.
  explicit Model(const MultibodySpec& spec);

  const std::string& name() const { return name_; }
  int num_bodies() const { return static_cast<int>(parent_.size()); }
  int nq() const { return nq_; }
  int nv() const { return nv_; }

  // Topology and joint data (index = body index = joint index).
  int parent(int i) const { return parent_[i]; }                 ///< −1 for the ground
  JointType joint_type(int i) const { return type_[i]; }
  int idx_q(int i) const { return idx_q_[i]; }
  int idx_v(int i) const { return idx_v_[i]; }
  int joint_nq(int i) const { return nq_i_[i]; }
  int joint_nv(int i) const { return nv_i_[i]; }
  double joint_damping(int i) const { return damping_[i]; }
  double lower_limit(int i) const { return lower_[i]; }
  double upper_limit(int i) const { return upper_[i]; }
  double max_effort(int i) const { return max_effort_[i]; }  ///< drive capacity (N·m or N)
  double max_rate(int i) const { return max_rate_[i]; }      ///< drive capacity (rad/s or m/s)
  const std::string& body_name(int i) const { return body_names_[i]; }
  const std::string& joint_name(int i) const { return joint_names_[i]; }
  const Shape& shape(int i) const { return shapes_[i]; }
  /// Body index by name; throws ModelError if unknown.
  int body_index(const std::string& name) const;
  /// Joint index (= child body index) by joint name; throws ModelError if unknown.
  int joint_index(const std::string& name) const;

  // Internal-frame data used by the algorithms.
  const Transform& tree_transform(int i) const { return X_tree_[i]; }  ///< parent internal → joint parent frame
  const Mat6& inertia(int i) const { return I_[i]; }                   ///< in the internal frame
  double mass(int i) const { return mass_[i]; }
  const Vec3& com_internal(int i) const { return com_[i]; }
  /// Internal frame of body i expressed in its user frame.
  const Placement& internal_in_user(int i) const { return internal_in_user_[i]; }
  /// A point given in body i's user frame, in its internal frame.
  Vec3 to_internal(int i, const Vec3& p_user) const {
    const Placement& P = internal_in_user_[i];
    return P.rotation.transpose() * (p_user - P.position);
  }

  /// Neutral configuration: zeros, identity quaternions.
  Eigen::VectorXd neutral() const;

  /// Columns of the 6×6 identity forming the joint's motion subspace S (internal frame).
  /// Revolute {2}, prismatic {5}, cylindrical {2, 5}, spherical {0, 1, 2}, free {0..5}.
  static const int* subspace_columns(JointType t, int& count) {
    static constexpr int kCols[6][6] = {{2}, {5}, {2, 5}, {0, 1, 2}, {0, 1, 2, 3, 4, 5}, {0}};
    static constexpr int kCount[6] = {1, 1, 2, 3, 6, 0};
    const int k = static_cast<int>(t);
    count = kCount[k];
    return kCols[k];
  }
  /// True when body i's only child is body i + 1 (chain segment; lets sweeps carry values
  /// in registers instead of through memory).
  bool single_child_next(int i) const { return single_child_next_[i]; }
  /// True when the tree transform of joint i is a pure translation (E = 1).
  bool tree_translation_only(int i) const { return tree_translation_only_[i]; }

 private:
  std::string name_;
  int nq_ = 0, nv_ = 0;
  std::vector<int> parent_, idx_q_, idx_v_, nq_i_, nv_i_;
  std::vector<char> single_child_next_, tree_translation_only_;
  std::vector<JointType> type_;
  std::vector<double> damping_, lower_, upper_, mass_, max_effort_, max_rate_;
  std::vector<std::string> body_names_, joint_names_;
  std::vector<Shape> shapes_;
  std::vector<Transform> X_tree_;
  std::vector<Mat6, Eigen::aligned_allocator<Mat6>> I_;
  std::vector<Vec3> com_;
  std::vector<Placement> internal_in_user_;
};

}  // namespace scn::mbd
