#include <scn/solve/events.hpp>

#include <stdexcept>

namespace scn::solve {

namespace {
void check_joint(const mbd::World& w, int mb, int joint, int k, bool velocity) {
  if (mb < 0 || mb >= w.num_multibodies()) throw std::invalid_argument("event: unknown multibody index");
  const mbd::Model& m = w.model(mb);
  if (joint < 0 || joint >= m.num_bodies()) throw std::invalid_argument("event: unknown joint index");
  const int n = velocity ? m.joint_nv(joint) : m.joint_nq(joint);
  if (k < 0 || k >= n)
    throw std::invalid_argument("event: joint '" + m.joint_name(joint) + "' has no coordinate " + std::to_string(k));
}
}  // namespace

StateEvent joint_position_reaches(const mbd::World& w, int mb, int joint, double target, Direction dir, int k) {
  check_joint(w, mb, joint, k, false);
  const int idx = w.q_offset(mb) + w.model(mb).idx_q(joint) + k;
  return {w.model(mb).joint_name(joint) + ".position", [idx, target](double, ConstVecRef x) { return x(idx) - target; },
          dir};
}

StateEvent joint_velocity_reaches(const mbd::World& w, int mb, int joint, double target, Direction dir, int k) {
  check_joint(w, mb, joint, k, true);
  const int idx = w.nq() + w.v_offset(mb) + w.model(mb).idx_v(joint) + k;
  return {w.model(mb).joint_name(joint) + ".velocity", [idx, target](double, ConstVecRef x) { return x(idx) - target; },
          dir};
}

StateEvent wire_length_reaches(mbd::World& w, const mbd::Wire& wire, double target, Direction dir) {
  mbd::World* world = &w;
  const mbd::Wire* el = &wire;
  return {wire.name() + ".length",
          [world, el, target](double t, ConstVecRef x) {
            world->update(t, x);
            return el->measure_length(*world) - target;
          },
          dir};
}

}  // namespace scn::solve
