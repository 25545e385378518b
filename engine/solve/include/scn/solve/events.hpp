#pragma once
// Ready-made state events for actors' end conditions ("until J1.angle reaches 75 deg",
// "W1.length reaches 10 m"). The world and the element must outlive the event.
#include <scn/mbd/forces.hpp>
#include <scn/solve/integrator.hpp>

namespace scn::solve {

/// g = q_k(joint) − target (rad or m): fires when the joint coordinate reaches target.
StateEvent joint_position_reaches(const mbd::World& w, int multibody, int joint, double target,
                                  Direction dir = Direction::either, int k = 0);
/// g = v_k(joint) − target (rad/s or m/s).
StateEvent joint_velocity_reaches(const mbd::World& w, int multibody, int joint, double target,
                                  Direction dir = Direction::either, int k = 0);
/// g = l(t, x) − target (m): the wire's current length between its end points; evaluates the
/// world's kinematics at (t, x).
StateEvent wire_length_reaches(mbd::World& w, const mbd::Wire& wire, double target,
                               Direction dir = Direction::either);

}  // namespace scn::solve
