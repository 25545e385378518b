#pragma once
// The reference chain of the multibody tests and benchmarks.
#include <string>

#include <scn/mbd/model.hpp>

namespace scn::mbd {

/// Planar chain of n revolute links about y, each 1 m along x, 1 kg, centre of mass at
/// mid-link, inertia diag(1e-3, 1/12, 1/12) kg·m². q = 0 is horizontal; +θ swings down (−z).
inline MultibodySpec chain_spec(int n, const std::string& name = "chain") {
  MultibodySpec s;
  s.name = name;
  for (int i = 0; i < n; ++i) {
    BodySpec b;
    b.name = "link" + std::to_string(i);
    b.mass = 1.0;
    b.com = Vec3(0.5, 0.0, 0.0);
    b.inertia = Vec3(1e-3, 1.0 / 12.0, 1.0 / 12.0).asDiagonal();
    s.bodies.push_back(b);
    JointSpec j;
    j.name = "J" + std::to_string(i);
    j.type = JointType::revolute;
    j.parent = i == 0 ? "world" : "link" + std::to_string(i - 1);
    j.child = b.name;
    j.parent_frame.position = i == 0 ? Vec3::Zero() : Vec3(1.0, 0.0, 0.0);
    j.axis = Vec3::UnitY();
    s.joints.push_back(j);
  }
  return s;
}

}  // namespace scn::mbd
