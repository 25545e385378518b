#include <scn/mbd/model.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace scn::mbd {

const char* to_string(JointType type) {
  switch (type) {
    case JointType::revolute: return "revolute";
    case JointType::prismatic: return "prismatic";
    case JointType::cylindrical: return "cylindrical";
    case JointType::spherical: return "spherical";
    case JointType::free: return "free";
    case JointType::fixed: return "fixed";
  }
  return "?";
}

namespace {

int joint_nq_of(JointType t) {
  switch (t) {
    case JointType::revolute:
    case JointType::prismatic: return 1;
    case JointType::cylindrical: return 2;
    case JointType::spherical: return 4;
    case JointType::free: return 7;
    case JointType::fixed: return 0;
  }
  return 0;
}

int joint_nv_of(JointType t) {
  int n = 0;
  Model::subspace_columns(t, n);
  return n;
}

bool uses_axis(JointType t) {
  return t == JointType::revolute || t == JointType::prismatic || t == JointType::cylindrical;
}

// Rotation A with A·e_z = a (a unit): the joint frame is re-oriented so the axis is +z.
Mat3 align_z_to(const Vec3& a) {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), a).toRotationMatrix();
}

bool is_rotation(const Mat3& R) {
  return (R.transpose() * R - Mat3::Identity()).norm() < 1e-9 && R.determinant() > 0.0;
}

std::string fmt_vec(const Vec3& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

void validate_body(const BodySpec& b) {
  if (b.name.empty()) throw ModelError("body with empty name");
  if (b.name == "world") throw ModelError("body name 'world' is reserved for the ground");
  if (!(b.mass > 0.0) || !std::isfinite(b.mass))
    throw ModelError("body '" + b.name + "': mass must be > 0, got " + std::to_string(b.mass));
  if (!b.com.allFinite()) throw ModelError("body '" + b.name + "': centre of mass is not finite");
  const Mat3& I = b.inertia;
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-9 * std::max(1.0, I.norm()))
    throw ModelError("body '" + b.name + "': inertia tensor is not symmetric");
  Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  const Vec3 l = es.eigenvalues();
  if (!(l.minCoeff() > 0.0))
    throw ModelError("body '" + b.name + "': inertia tensor is not positive definite, principal moments " +
                     fmt_vec(l));
  const double tol = 1e-9 * l.maxCoeff();
  if (l(0) + l(1) < l(2) - tol || l(0) + l(2) < l(1) - tol || l(1) + l(2) < l(0) - tol)
    throw ModelError("body '" + b.name + "': principal moments " + fmt_vec(l) +
                     " break the triangle inequality");
}

}  // namespace

Model::Model(const MultibodySpec& spec) : name_(spec.name) {
  const std::string where = spec.name.empty() ? std::string("multibody") : "multibody '" + spec.name + "'";
  if (spec.bodies.empty()) throw ModelError(where + ": has no bodies");
  std::map<std::string, int> body_of;
  for (int i = 0; i < static_cast<int>(spec.bodies.size()); ++i) {
    validate_body(spec.bodies[i]);
    if (!body_of.emplace(spec.bodies[i].name, i).second)
      throw ModelError("body '" + spec.bodies[i].name + "': defined twice");
  }
  // Inboard joint of every body.
  std::vector<int> inboard(spec.bodies.size(), -1);
  std::map<std::string, int> joint_names;
  for (int j = 0; j < static_cast<int>(spec.joints.size()); ++j) {
    const JointSpec& js = spec.joints[j];
    const std::string jn = "joint '" + js.name + "'";
    if (js.name.empty()) throw ModelError("joint with empty name (child '" + js.child + "')");
    if (!joint_names.emplace(js.name, j).second) throw ModelError(jn + ": defined twice");
    auto c = body_of.find(js.child);
    if (c == body_of.end()) throw ModelError(jn + ": unknown child body '" + js.child + "'");
    if (!js.parent.empty() && js.parent != "world" && !body_of.count(js.parent))
      throw ModelError(jn + ": unknown parent body '" + js.parent + "'");
    if (js.parent == js.child) throw ModelError(jn + ": body '" + js.child + "' is its own parent");
    if (inboard[c->second] >= 0)
      throw ModelError(jn + ": body '" + js.child + "' already has inboard joint '" +
                       spec.joints[inboard[c->second]].name + "' (a body has exactly one parent)");
    inboard[c->second] = j;
    if (uses_axis(js.type) && !(js.axis.norm() > 1e-12) )
      throw ModelError(jn + ": zero axis");
    if (!js.axis.allFinite()) throw ModelError(jn + ": axis is not finite");
    if (!is_rotation(js.parent_frame.rotation) || !is_rotation(js.child_frame.rotation))
      throw ModelError(jn + ": frame rotation is not a proper rotation matrix");
    if (!(js.lower <= js.upper)) throw ModelError(jn + ": lower limit above upper limit");
    if (!(js.max_effort > 0.0)) throw ModelError(jn + ": max_torque / max_force must be > 0");
    if (!(js.max_rate > 0.0)) throw ModelError(jn + ": max_rate must be > 0");
    if (!(js.damping >= 0.0)) throw ModelError(jn + ": damping must be >= 0");
  }
  for (std::size_t i = 0; i < spec.bodies.size(); ++i)
    if (inboard[i] < 0) throw ModelError("body '" + spec.bodies[i].name + "': has no inboard joint");

  // Parents-first order; bodies that never reach the ground lie on a loop.
  std::vector<int> order, new_index(spec.bodies.size(), -1);
  std::vector<bool> placed(spec.bodies.size(), false);
  bool progress = true;
  while (progress && order.size() < spec.bodies.size()) {
    progress = false;
    for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
      if (placed[i]) continue;
      const std::string& par = spec.joints[inboard[i]].parent;
      const bool ground = par.empty() || par == "world";
      if (ground || placed[body_of[par]]) {
        placed[i] = true;
        new_index[i] = static_cast<int>(order.size());
        order.push_back(static_cast<int>(i));
        progress = true;
      }
    }
  }
  if (order.size() < spec.bodies.size()) {
    for (std::size_t i = 0; i < spec.bodies.size(); ++i)
      if (!placed[i])
        throw ModelError("joint '" + spec.joints[inboard[i]].name + "': body '" + spec.bodies[i].name +
                         "' is on a loop (the bodies do not form a tree rooted at the world)");
  }

  const int n = static_cast<int>(order.size());
  parent_.resize(n); idx_q_.resize(n); idx_v_.resize(n); nq_i_.resize(n); nv_i_.resize(n);
  type_.resize(n); damping_.resize(n); lower_.resize(n); upper_.resize(n); mass_.resize(n);
  max_effort_.resize(n); max_rate_.resize(n);
  body_names_.resize(n); joint_names_.resize(n); shapes_.resize(n); X_tree_.resize(n);
  I_.resize(n); com_.resize(n); internal_in_user_.resize(n);
  std::vector<Mat3> axis_align(n, Mat3::Identity());
  for (int k = 0; k < n; ++k) {
    const BodySpec& b = spec.bodies[order[k]];
    const JointSpec& js = spec.joints[inboard[order[k]]];
    const bool ground = js.parent.empty() || js.parent == "world";
    parent_[k] = ground ? -1 : new_index[body_of[js.parent]];
    type_[k] = js.type;
    nq_i_[k] = joint_nq_of(js.type);
    nv_i_[k] = joint_nv_of(js.type);
    idx_q_[k] = nq_; idx_v_[k] = nv_;
    nq_ += nq_i_[k]; nv_ += nv_i_[k];
    damping_[k] = js.damping; lower_[k] = js.lower; upper_[k] = js.upper;
    max_effort_[k] = js.max_effort; max_rate_[k] = js.max_rate;
    body_names_[k] = b.name; joint_names_[k] = js.name; shapes_[k] = b.shape;
    mass_[k] = b.mass;
    if (uses_axis(js.type)) axis_align[k] = align_z_to(js.axis.normalized());
    // Internal frame = child joint frame rotated so the axis is +z.
    Placement P;
    P.position = js.child_frame.position;
    P.rotation = js.child_frame.rotation * axis_align[k];
    internal_in_user_[k] = P;
    com_[k] = P.rotation.transpose() * (b.com - P.position);
    const Mat3 Iin = P.rotation.transpose() * b.inertia * P.rotation;
    I_[k] = spatial_inertia(b.mass, com_[k], Iin);
  }
  single_child_next_.assign(n, 0);
  {
    std::vector<int> children(n, 0);
    for (int k = 1; k < n; ++k)
      if (parent_[k] >= 0) ++children[parent_[k]];
    for (int k = 0; k + 1 < n; ++k) single_child_next_[k] = (children[k] == 1 && parent_[k + 1] == k) ? 1 : 0;
  }
  // Tree transforms: parent internal frame → this joint's parent frame (axis-aligned).
  for (int k = 0; k < n; ++k) {
    const JointSpec& js = spec.joints[inboard[order[k]]];
    Vec3 pos = js.parent_frame.position;            // in parent user frame (or world)
    Mat3 rot = js.parent_frame.rotation * axis_align[k];
    if (parent_[k] >= 0) {
      const Placement& Pp = internal_in_user_[parent_[k]];
      pos = Pp.rotation.transpose() * (pos - Pp.position);
      rot = Pp.rotation.transpose() * rot;
    }
    // B = joint parent frame, A = parent internal: E maps A coords to B coords.
    X_tree_[k].E = rot.transpose();
    X_tree_[k].r = pos;
  }
  tree_translation_only_.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    // Snap rotations that are the identity to rounding so the revolute fast path applies.
    if ((X_tree_[k].E - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-14) {
      X_tree_[k].E.setIdentity();
      tree_translation_only_[k] = 1;
    }
  }
}

int Model::body_index(const std::string& name) const {
  auto it = std::find(body_names_.begin(), body_names_.end(), name);
  if (it == body_names_.end()) throw ModelError("multibody '" + name_ + "': unknown body '" + name + "'");
  return static_cast<int>(it - body_names_.begin());
}

int Model::joint_index(const std::string& name) const {
  auto it = std::find(joint_names_.begin(), joint_names_.end(), name);
  if (it == joint_names_.end()) throw ModelError("multibody '" + name_ + "': unknown joint '" + name + "'");
  return static_cast<int>(it - joint_names_.begin());
}

Eigen::VectorXd Model::neutral() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq_);
  for (int i = 0; i < num_bodies(); ++i) {
    if (type_[i] == JointType::spherical) q(idx_q_[i]) = 1.0;
    if (type_[i] == JointType::free) q(idx_q_[i] + 3) = 1.0;
  }
  return q;
}

}  // namespace scn::mbd
