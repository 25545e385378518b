// The `support` force module against closed forms: the load of a uniformly pressed face, the
// weight of a rigid block shared by four pads by lever arms (statics), Coulomb friction on an
// incline (sticking below tan φ = μ, sliding at g(sin φ − μ cos φ) above) and a block carried
// by a moving deck.
#include <gtest/gtest.h>

#include <cmath>

#include <scn/solve/statics.hpp>

#include "shipped_fixtures.hpp"

namespace scn::test {
namespace {


using mbd::JointType;
using mbd::Vec3;
using plugin::Settings;

plugin::Target target(mbd::BodyRef b) { return body_target(b, "Block"); }
double observe(mbd::World& w, const std::string& element, const std::string& name) {
  const std::optional<double> v = plugin::observable(w.force(element), name);
  EXPECT_TRUE(v.has_value()) << element << "." << name;
  return v.value_or(NAN);
}

/// One box body named Block on a joint of the given type (free: 6 coordinates).
mbd::MultibodySpec box_body(const std::string& mb, JointType type, double m, Vec3 size, Vec3 com = Vec3::Zero()) {
  mbd::MultibodySpec s = one_body(mb, type, Vec3::UnitZ(), m, com,
                                  {m * (size.y() * size.y() + size.z() * size.z()) / 12,
                                   m * (size.x() * size.x() + size.z() * size.z()) / 12,
                                   m * (size.x() * size.x() + size.y() * size.y()) / 12});
  s.bodies[0].name = "Block";
  s.joints[0].child = "Block";
  s.bodies[0].shape.kind = mbd::Shape::Kind::box;
  s.bodies[0].shape.size = size;
  return s;
}

/// Writes a free body's pose (position, z-y-x Euler angles) and world velocity into x.
void set_pose(const mbd::World& w, Eigen::VectorXd& x, int mb, Vec3 p, Vec3 v = Vec3::Zero()) {
  mbd::VecX pose(7);
  pose << p.x(), p.y(), p.z(), 1, 0, 0, 0;
  w.set_joint_position(x, mb, 0, pose);
  mbd::VecX vel = mbd::VecX::Zero(6);
  vel.tail<3>() = v;
  w.set_joint_velocity(x, mb, 0, vel);
}

Settings ground_support(double k, double c = 0.0, double mu = 0.0) {
  Settings s;
  s.set("with", body_ref(mbd::BodyRef::ground(), "ground"));
  s.set("stiffness", num(k));
  s.set("damping", num(c));
  s.set("friction", num(mu));
  return s;
}

/// RK4 at step h from x to t_end; calls f(t, x) after every step when given.
template <class F>
Eigen::VectorXd integrate(mbd::World& w, Eigen::VectorXd x, double t_end, double h, F&& f) {
  solve::WorldSystem sys(w);
  solve::IntegratorOptions o;
  o.step = h;
  auto integ = solve::make_integrator("rk4", sys, o);
  integ->reset(0.0, x);
  for (double t = h; t <= t_end + 0.5 * h; t += h) {
    integ->advance(t);
    f(integ->time(), integ->state());
  }
  return integ->state();
}

// A face pressed uniformly to depth δ carries k″·A·δ whatever the grid: face mode (the box's
// bottom, 6 × 4 m) and pad mode (a 1.5 × 0.8 m pad under it).
TEST(SupportModule, UniformlyPressedFaceLoadDoesNotDependOnTheGrid) {
  const double k = 3.0e7, depth = 2e-3;
  const Vec3 size(6.0, 4.0, 2.0);
  for (bool pad : {false, true}) {
    for (auto [nx, ny] : {std::pair{1, 1}, {3, 3}, {5, 4}, {17, 11}}) {
      mbd::World w;
      w.add_multibody(mbd::Model(box_body("b", JointType::prismatic, 1000.0, size)));
      Settings s = ground_support(k);
      s.set("points_x", num(nx));
      s.set("points_y", num(ny));
      if (pad) {
        s.set("pad_centre", vec(Vec3(0.7, -0.9, 0.0)));
        s.set("pad_length", num(1.5));
        s.set("pad_width", num(0.8));
      }
      add(w, "support", "S", target({0, 0}), s);
      Eigen::VectorXd x = w.initial_state();
      x(0) = 0.5 * size.z() - depth;
      w.update(0.0, x);
      const double area = pad ? 1.5 * 0.8 : size.x() * size.y();
      EXPECT_NEAR(observe(w, "S", "load") / (k * area * depth), 1.0, 1e-12) << pad << " " << nx << "x" << ny;
      EXPECT_EQ(observe(w, "S", "in_contact"), 1.0);
      x(0) = 0.5 * size.z() + 1e-4;  // lifted 0.1 mm: nothing
      w.update(0.0, x);
      EXPECT_EQ(observe(w, "S", "load"), 0.0);
      EXPECT_EQ(observe(w, "S", "on_support"), 0.0);
    }
  }
}

// The face is the shape's, where the shape sits (its centre 1.5 m above the body origin, as
// `shape_centre = [0, 0, 1.5] m` gives): the same load at the origin 1.5 m lower, in face and
// pad mode.
TEST(SupportModule, FaceIsWhereTheShapeCentreIs) {
  const double k = 3.0e7, depth = 2e-3;
  const Vec3 size(6.0, 4.0, 2.0), centre(0.0, 0.0, 1.5);
  for (bool pad : {false, true}) {
    auto spec = box_body("b", JointType::prismatic, 1000.0, size);
    spec.bodies[0].shape.centre = centre;
    mbd::World w;
    w.add_multibody(mbd::Model(spec));
    Settings s = ground_support(k);
    if (pad) {
      s.set("pad_length", num(1.5));
      s.set("pad_width", num(0.8));
    }
    add(w, "support", "S", target({0, 0}), s);
    Eigen::VectorXd x = w.initial_state();
    x(0) = 0.5 * size.z() - centre.z() - depth;
    w.update(0.0, x);
    const double area = pad ? 1.5 * 0.8 : size.x() * size.y();
    EXPECT_NEAR(observe(w, "S", "load") / (k * area * depth), 1.0, 1e-12) << pad;
    x(0) = 0.5 * size.z() - depth;  // where a shape about the origin would touch: clear
    w.update(0.0, x);
    EXPECT_EQ(observe(w, "S", "load"), 0.0) << pad;
  }
}

// A cylinder standing on its end disc carries k″·π r²·δ.
TEST(SupportModule, CylinderEndDiscCarriesItsArea) {
  const double k = 1.0e8, depth = 1e-3, r = 1.5;
  mbd::MultibodySpec spec = box_body("c", JointType::prismatic, 1000.0, {1, 1, 1});
  spec.bodies[0].shape.kind = mbd::Shape::Kind::cylinder;
  spec.bodies[0].shape.size = Vec3(r, 4.0, 0.0);
  mbd::World w;
  w.add_multibody(mbd::Model(spec));
  add(w, "support", "S", target({0, 0}), ground_support(k));
  Eigen::VectorXd x = w.initial_state();
  x(0) = 2.0 - depth;
  w.update(0.0, x);
  EXPECT_NEAR(observe(w, "S", "load") / (k * M_PI * r * r * depth), 1.0, 1e-12);
}

// A rigid block with its centre of mass off-centre by (e_x, e_y) on four equal pads at
// (±a, ±b): the linear-spring solution R = W/4 (1 ± e_x/a ± e_y/b) (lever arms, e the centre
// of mass's position over the pads' centre), found by the statics solver from a guess 5 cm
// above the pads.
TEST(SupportModule, FourPadsShareTheWeightByLeverArms) {
  const double m = 800e3, a = 7.0, b = 5.0, ex = 1.2, ey = -0.8, k = 2.0e8, pad = 2.0;
  const Vec3 size(20.0, 15.0, 8.0);
  mbd::World w;
  w.add_multibody(mbd::Model(box_body("b", JointType::free, m, size, Vec3(ex, ey, 0.0))));
  add(w, "gravity", "G", {}, {});
  const std::array<Vec3, 4> at = {Vec3(a, b, 0), Vec3(-a, b, 0), Vec3(-a, -b, 0), Vec3(a, -b, 0)};
  for (int i = 0; i < 4; ++i) {
    Settings s = ground_support(k, 1e6, 0.3);
    s.set("pad_centre", vec(at[i] + Vec3(0, 0, 1.2)));  // keel blocks 1.2 m high
    s.set("pad_length", num(pad));
    s.set("pad_width", num(pad));
    add(w, "support", "S" + std::to_string(i + 1), target({0, 0}), s);
  }
  Eigen::VectorXd x = w.initial_state();
  set_pose(w, x, 0, Vec3(0.0, 0.0, 1.2 + 4.0 + 0.05));
  const solve::StaticsResult r = solve::solve_statics(w, x, std::vector<bool>(static_cast<std::size_t>(w.nv()), false));
  ASSERT_TRUE(r.converged) << r.message;
  const double W = m * g0;
  // The centre of mass where the statics left it (the block may shift and turn a little
  // while it settles from the guess; nothing holds it sideways at rest).
  const Vec3 G = w.point_position({0, 0}, Vec3(ex, ey, 0.0));
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    // The pads' own area moments resist the tilt too: a² → a² + (L²/12)(1 − 1/n²), the
    // second moment of a pad on its n × n midpoint grid (n = 3 by default for 2 m).
    const double ip = pad * pad / 12 * (1 - 1.0 / 9);
    const double ref = W / 4 * (1 + G.x() * at[i].x() / (a * a + ip) + G.y() * at[i].y() / (b * b + ip));
    const double lever = W / 4 * (1 + G.x() * at[i].x() / (a * a) + G.y() * at[i].y() / (b * b));
    EXPECT_NEAR(observe(w, "S" + std::to_string(i + 1), "load") / lever, 1.0, 0.01);  // point supports
    const double load = observe(w, "S" + std::to_string(i + 1), "load");
    EXPECT_NEAR(load / ref, 1.0, 1e-6) << "S" << i + 1;
    RecordProperty("S" + std::to_string(i + 1) + "_share_error", ::testing::PrintToString(load / ref - 1));
    RecordProperty("com_shift", ::testing::PrintToString(std::hypot(G.x() - ex, G.y() - ey)));
    sum += load;
  }
  EXPECT_NEAR(sum / W, 1.0, 1e-9);
}

// A 1 t box on a plane inclined at φ (gravity turned by φ about y), μ = 0.3. Above tan φ = μ
// it slides at a = g (sin φ − μ cos φ) (2 %). Below, the regularised friction lets it creep
// at the speed where μ F_n |v|/v_s balances m g sin φ: v = v_s tan φ / μ — its displacement
// is bounded by that creep, far below what sliding would give.
TEST(SupportModule, InclineSticksBelowTheFrictionAngleAndSlidesAbove) {
  const double m = 1000.0, mu = 0.3, vs = 0.01, k = 5.0e6, size = 2.0;
  const double c = 2.0 * std::sqrt(k * size * size * m) / (size * size);  // critical in heave
  for (double phi_deg : {10.0, 25.0}) {
    const double phi = phi_deg * M_PI / 180;
    mbd::World w;
    w.add_multibody(mbd::Model(box_body("b", JointType::free, m, {size, size, 1.0})));
    Settings gs;
    gs.set("g", vec(g0 * Vec3(std::sin(phi), 0.0, -std::cos(phi))));
    add(w, "gravity", "G", {}, gs);
    Settings s = ground_support(k, c, mu);
    s.set("slip_velocity", num(vs));
    add(w, "support", "S", target({0, 0}), s);
    Eigen::VectorXd x = w.initial_state();
    const double sink = m * g0 * std::cos(phi) / (k * size * size);
    set_pose(w, x, 0, Vec3(0.0, 0.0, 0.5 - sink));
    const int nq = w.nq();
    double v1 = 0, v2 = 0, x2 = 0;
    const double t1 = 1.0, t2 = 3.0;
    integrate(w, x, t2, 1e-3, [&](double t, const Eigen::VectorXd& st) {
      const double vx = st(nq + 3);  // body-frame v_o.x (the block stays level)
      if (std::abs(t - t1) < 1e-9) v1 = vx;
      if (std::abs(t - t2) < 1e-9) v2 = vx, x2 = st(0);
    });
    if (std::tan(phi) > mu) {
      const double a_ref = g0 * (std::sin(phi) - mu * std::cos(phi));
      EXPECT_NEAR((v2 - v1) / (t2 - t1) / a_ref, 1.0, 0.02);
      RecordProperty("slide_accel_error", ::testing::PrintToString((v2 - v1) / (t2 - t1) / a_ref - 1));
    } else {
      const double creep = vs * std::tan(phi) / mu;
      EXPECT_NEAR(v2 / creep, 1.0, 0.02);
      EXPECT_LT(std::abs(x2), 1.02 * creep * t2 + 1e-3);
      EXPECT_LT(std::abs(x2), 0.01 * 0.5 * g0 * std::sin(phi) * t2 * t2);  // vs. frictionless sliding
    }
  }
}

// A 50 t block set at rest on a 2000 t barge deck moving at 1 m/s (the barge on a
// frictionless slide): friction accelerates the block at μ g until both move at the common
// speed M v0 / (M + m) (momentum).
TEST(SupportModule, MovingDeckCarriesTheBlockByFriction) {
  const double M = 2000e3, m = 50e3, v0 = 1.0, mu = 0.25, k = 1.0e8;
  mbd::World w;
  mbd::MultibodySpec barge = box_body("barge", JointType::prismatic, M, {60.0, 20.0, 4.0});
  barge.bodies[0].name = "Barge";
  barge.joints[0].child = "Barge";
  barge.joints[0].axis = Vec3::UnitX();
  const int bm = w.add_multibody(mbd::Model(barge));
  const int km = w.add_multibody(mbd::Model(box_body("blk", JointType::free, m, {6.0, 4.0, 3.0})));
  add(w, "gravity", "G", {}, {});
  Settings s;
  s.set("with", body_ref({bm, 0}, "Barge"));
  s.set("stiffness", num(k));
  s.set("damping", num(2.0 * std::sqrt(k * 24.0 * m) / 24.0));
  s.set("friction", num(mu));
  s.set("slip_velocity", num(0.01));
  add(w, "support", "Deck", target({km, 0}), s);
  Eigen::VectorXd x = w.initial_state();
  x(w.nq() + w.v_offset(bm)) = v0;
  set_pose(w, x, km, Vec3(0.0, 0.0, 2.0 + 1.5 - m * g0 / (k * 24.0)));
  const int vk = w.nq() + w.v_offset(km) + 3;
  double v_at_half = 0;
  const double v_common = M * v0 / (M + m);
  const double t_slip = (v_common) / (mu * g0);  // block's time to reach the common speed
  const Eigen::VectorXd xe = integrate(w, x, 1.5, 1e-3, [&](double t, const Eigen::VectorXd& st) {
    if (std::abs(t - 0.2) < 1e-9) v_at_half = st(vk);
  });
  ASSERT_GT(t_slip, 0.2);
  EXPECT_NEAR(v_at_half / (mu * g0 * 0.2), 1.0, 0.02);  // accelerating at μ g while it slips
  EXPECT_NEAR(xe(vk) / v_common, 1.0, 0.01);             // then carried with the deck
  EXPECT_NEAR(xe(w.nq() + w.v_offset(bm)) / v_common, 1.0, 0.01);
  w.update(1.5, xe);
  EXPECT_NEAR(observe(w, "Deck", "load") / (m * g0), 1.0, 0.01);
}

// The registry reports a SettingError as a CreateError carrying its message.
std::string create_error(mbd::World& w, const Settings& s) {
  try {
    add(w, "support", "S", target({0, 0}), s);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(SupportModule, RefusesBadSettings) {
  mbd::World w;
  w.add_multibody(mbd::Model(box_body("b", JointType::prismatic, 1000.0, {1, 1, 1})));
  Settings s = ground_support(1e6);
  s.set("pad_length", num(1.0));
  EXPECT_NE(create_error(w, s).find("give both 'pad_length' and 'pad_width', or neither"), std::string::npos);
  Settings s2 = ground_support(1e6);
  s2.set("points_x", num(2.5));
  EXPECT_NE(create_error(w, s2).find("'points_x' must be a whole number"), std::string::npos);
  mbd::World w2;
  w2.add_multibody(mbd::Model(one_body("p", JointType::prismatic, Vec3::UnitZ(), 10.0)));  // no shape
  EXPECT_NE(create_error(w2, ground_support(1e6)).find("needs a box or cylinder shape"), std::string::npos);
}

}  // namespace
}  // namespace scn::test
