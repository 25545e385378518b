#pragma once
// Models shared by the mbd and solve tests.
#include <scn/mbd/chain.hpp>
#include <scn/mbd/forces.hpp>
#include <scn/mbd/model.hpp>

#include <random>
#include <string>

namespace scn::test {

using namespace scn::mbd;


/// Random rotation from a seeded generator.
inline Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

inline Vec3 random_vec(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(rng), u(rng), u(rng));
}

/// Random tree of n bodies mixing revolute, prismatic, spherical, free, cylindrical and fixed
/// joints, with random frames, axes and SPD inertias that satisfy the triangle inequality.
inline MultibodySpec random_tree(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MultibodySpec s;
  s.name = "tree";
  const JointType kinds[] = {JointType::revolute, JointType::prismatic, JointType::spherical,
                             JointType::free, JointType::cylindrical, JointType::revolute, JointType::fixed};
  for (int i = 0; i < n; ++i) {
    BodySpec b;
    b.name = "b" + std::to_string(i);
    b.mass = 0.5 + 2.0 * u(rng);
    b.com = random_vec(rng, 0.5);
    const Vec3 l(0.2 + u(rng), 0.2 + u(rng), 0.2 + u(rng));  // kg·m² principal moments from a box
    const Vec3 pm(l.y() + l.z(), l.x() + l.z(), l.x() + l.y());
    const Mat3 R = random_rotation(rng);
    b.inertia = R * pm.asDiagonal() * R.transpose();
    b.inertia = 0.5 * (b.inertia + b.inertia.transpose()).eval();
    s.bodies.push_back(b);
    JointSpec j;
    j.name = "j" + std::to_string(i);
    j.type = (i == 0) ? JointType::free : kinds[static_cast<int>(u(rng) * 7) % 7];
    j.parent = i == 0 ? "world" : "b" + std::to_string(static_cast<int>(u(rng) * i));
    j.child = b.name;
    j.parent_frame.position = random_vec(rng);
    j.parent_frame.rotation = random_rotation(rng);
    j.child_frame.position = random_vec(rng, 0.3);
    j.child_frame.rotation = random_rotation(rng);
    j.axis = random_vec(rng) + Vec3(0.0, 0.0, 0.1);
    s.joints.push_back(j);
  }
  return s;
}

/// Random configuration with unit quaternions and a random velocity.
inline void random_state(const Model& m, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  std::normal_distribution<double> n(0.0, 1.0);
  q.resize(m.nq());
  v.resize(m.nv());
  for (int i = 0; i < m.nq(); ++i) q(i) = n(rng);
  for (int i = 0; i < m.nv(); ++i) v(i) = n(rng);
  normalize(m, q);
}

}  // namespace scn::test
