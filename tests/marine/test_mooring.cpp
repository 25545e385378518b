// The catenary solver and the mooring module against the closed-form catenary, Irvine's elastic
// catenary equations solved here independently (plain bisection), and the dynamics they imply.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include <Eigen/Eigenvalues>

#include <scn/solve/integrator.hpp>
#include <scn/solve/system.hpp>

#include "catenary.hpp"
#include "marine_support.hpp"

namespace scn::test {
namespace {

using marine::CatenaryLine;
using marine::CatenarySolution;
using marine::solve_catenary;
using mbd::Vec3;

// ---- reference answers, written from the textbook equations ----

// Root of an increasing function f on [lo, hi] by bisection.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 300; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct HV {
  double H, V;
};

// Irvine (1981), elastic catenary, fully suspended (no seabed).
double irvine_x(double H, double V, double w, double L, double EA) {
  return H / w * (std::asinh(V / H) - std::asinh((V - w * L) / H)) + H * L / EA;
}
double irvine_z(double H, double V, double w, double L, double EA) {
  return H / w * (std::sqrt(1 + V * V / (H * H)) - std::sqrt(1 + (V - w * L) * (V - w * L) / (H * H))) +
         (V * L - 0.5 * w * L * L) / EA;
}
// With the seabed (suspended length V/w, no friction).
double seabed_x(double H, double V, double w, double L, double EA) {
  return L - V / w + H / w * std::asinh(V / H) + H * L / EA;
}
double seabed_z(double H, double V, double w, double /*L*/, double EA) {
  return H / w * (std::sqrt(1 + V * V / (H * H)) - 1) + V * V / (2 * EA * w);
}

HV reference(bool seabed, double w, double L, double EA, double X, double Z) {
  auto xf = seabed ? seabed_x : irvine_x;
  auto zf = seabed ? seabed_z : irvine_z;
  const double vlo = seabed ? 0.0 : -50 * w * L, vhi = seabed ? w * L : 50 * w * L;
  auto v_of = [&](double H) { return bisect([&](double V) { return zf(H, V, w, L, EA) - Z; }, vlo, vhi); };
  const double H = bisect([&](double h) { return xf(h, v_of(h), w, L, EA) - X; }, 1e-6 * w * L, 1e4 * w * L);
  return {H, v_of(H)};
}

// Inextensible catenary between two points (closed form): √(L² − Z²) = 2a sinh(X/2a), a = H/w;
// the fairlead sits at x_f/a = atanh(Z/L) + X/(2a) from the vertex, so V = w a sinh(x_f/a).
HV inextensible(double w, double L, double X, double Z) {
  const double chord = std::sqrt(L * L - Z * Z);
  const double a = bisect([&](double aa) { return chord - 2 * aa * std::sinh(X / (2 * aa)); }, 1e-3 * L, 1e6 * L);
  return {w * a, w * a * std::sinh(std::atanh(Z / L) + X / (2 * a))};
}

// ---- the solver ----

TEST(Catenary, InextensibleLineMatchesClosedFormCatenary) {
  CatenaryLine line{100.0, 500.0, 1e16, false, 0.0};
  double worst = 0.0;
  for (auto [X, Z] : {std::pair{80.0, 30.0}, {60.0, -20.0}, {95.0, 10.0}, {50.0, 0.0}, {20.0, 70.0}}) {
    const CatenarySolution s = solve_catenary(line, X, Z);
    const HV r = inextensible(line.weight, line.length, X, Z);
    worst = std::max({worst, std::abs(s.H / r.H - 1.0), std::abs(s.V - r.V) / std::hypot(r.H, r.V)});
    ASSERT_TRUE(s.converged) << X << " " << Z;
    EXPECT_NEAR(s.H / r.H, 1.0, 1e-7) << X << " " << Z;
    EXPECT_NEAR(s.V, r.V, 1e-7 * std::hypot(r.H, r.V)) << X << " " << Z;
    EXPECT_NEAR(s.anchor_V, r.V - line.weight * line.length, 1e-7 * std::hypot(r.H, r.V));
  }
  RecordProperty("worst_relative_error", [&] { char b[32]; std::snprintf(b, sizeof b, "%.2e", worst); return std::string(b); }());
}

TEST(Catenary, ElasticLineMatchesIrvine) {
  // A stretchy line (EA/wL ≈ 125): slack, taut (chord longer than L), and sagging below the anchor.
  CatenaryLine line{300.0, 800.0, 3e7, false, 0.0};
  double worst = 0.0;
  for (auto [X, Z] : {std::pair{270.0, 120.0}, {290.0, 100.0}, {200.0, 50.0}, {250.0, -80.0}}) {
    const CatenarySolution s = solve_catenary(line, X, Z);
    const HV r = reference(false, line.weight, line.length, line.EA, X, Z);
    worst = std::max({worst, std::abs(s.H / r.H - 1.0), std::abs(s.V - r.V) / std::hypot(r.H, r.V)});
    ASSERT_TRUE(s.converged);
    EXPECT_NEAR(s.H / r.H, 1.0, 1e-8) << X << " " << Z;  // the solver stops at a residual of 1e-10 L
    EXPECT_NEAR(s.V, r.V, 1e-8 * std::hypot(r.H, r.V)) << X << " " << Z;
  }
  RecordProperty("worst_relative_error", [&] { char b[32]; std::snprintf(b, sizeof b, "%.2e", worst); return std::string(b); }());
}

TEST(Catenary, ElasticLineOnTheSeabedMatchesIrvine) {
  CatenaryLine line{600.0, 1000.0, 5e8, true, 0.0};
  double worst = 0.0;
  for (auto [X, Z] : {std::pair{540.0, 100.0}, {510.0, 100.0}, {580.0, 100.0}, {420.0, 250.0}}) {
    const CatenarySolution s = solve_catenary(line, X, Z);
    const HV r = reference(true, line.weight, line.length, line.EA, X, Z);
    worst = std::max({worst, std::abs(s.H / r.H - 1.0), std::abs(s.V / r.V - 1.0)});
    ASSERT_TRUE(s.converged);
    EXPECT_EQ(s.regime, CatenarySolution::Regime::touchdown) << X;
    EXPECT_NEAR(s.H / r.H, 1.0, 1e-8) << X << " " << Z;
    EXPECT_NEAR(s.V / r.V, 1.0, 1e-8) << X << " " << Z;
  }
  RecordProperty("worst_relative_error", [&] { char b[32]; std::snprintf(b, sizeof b, "%.2e", worst); return std::string(b); }());
}

TEST(Catenary, LinePartlyOnTheSeabedBalancesItsWeight) {
  CatenaryLine line{600.0, 1000.0, 5e8, true, 0.0};
  const CatenarySolution s = solve_catenary(line, 540.0, 100.0);
  ASSERT_GT(s.laid_length, 10.0);
  // The fairlead carries the weight of the suspended part; the laid part none.
  EXPECT_NEAR(s.V, line.weight * (line.length - s.laid_length), 1e-6);
  EXPECT_EQ(s.anchor_V, 0.0);
  EXPECT_EQ(s.anchor_angle(), 0.0);
  EXPECT_NEAR(s.anchor_H, s.H, 1e-9 * s.H);  // no friction: H is constant along the line
  // Pulled further out, the touch-down point moves towards the anchor and the line lifts it.
  const CatenarySolution far = solve_catenary(line, 595.0, 100.0);
  EXPECT_LT(far.laid_length, s.laid_length);
  const CatenarySolution lift = solve_catenary(line, 600.0, 100.0);
  EXPECT_EQ(lift.regime, CatenarySolution::Regime::suspended);
  EXPECT_GT(lift.anchor_angle(), 0.0);
  EXPECT_NEAR(lift.anchor_V, lift.V - line.weight * line.length, 1e-9 * lift.V);
}

TEST(Catenary, TautStraightLineIsEATimesStrain) {
  const double L = 200.0, EA = 1e8, X = 180.0, Z = 90.0, l = std::hypot(X, Z);
  const double T = EA * (l / L - 1.0);
  const CatenarySolution bar = solve_catenary({L, 0.0, EA, true, 0.0}, X, Z);  // weightless
  EXPECT_NEAR(bar.tension(), T, 1e-9 * T);
  EXPECT_NEAR(bar.H, T * X / l, 1e-9 * T);
  // A nearly weightless catenary tends to the same bar.
  const CatenarySolution light = solve_catenary({L, 1e-6, EA, false, 0.0}, X, Z);
  ASSERT_TRUE(light.converged);
  EXPECT_NEAR(light.tension() / T, 1.0, 1e-7);
  EXPECT_EQ(solve_catenary({L, 0.0, EA, true, 0.0}, 100.0, 100.0).tension(), 0.0);  // shorter than L: slack
}

// ∂(H, V)/∂(X, Z) by central differences of the solver.
std::array<double, 4> fd_stiffness(const CatenaryLine& line, double X, double Z, double h) {
  auto hv = [&](double x, double z) { return solve_catenary(line, x, z); };
  const auto xp = hv(X + h, Z), xm = hv(X - h, Z), zp = hv(X, Z + h), zm = hv(X, Z - h);
  return {(xp.H - xm.H) / (2 * h), (zp.H - zm.H) / (2 * h), (xp.V - xm.V) / (2 * h), (zp.V - zm.V) / (2 * h)};
}

TEST(Catenary, StiffnessByFiniteDifferencesIsSymmetricPositiveDefinite) {
  for (auto [line, X, Z] : {std::tuple{CatenaryLine{600.0, 1000.0, 5e8, true, 0.0}, 540.0, 100.0},
                            {CatenaryLine{300.0, 800.0, 3e7, false, 0.0}, 270.0, 120.0},
                            {CatenaryLine{600.0, 1000.0, 5e8, true, 0.0}, 600.0, 100.0}}) {
    const auto K = fd_stiffness(line, X, Z, 1e-3);
    const double scale = std::abs(K[0]) + std::abs(K[3]);
    EXPECT_NEAR(K[1], K[2], 1e-5 * scale);
    EXPECT_GT(K[0], 0.0);
    EXPECT_GT(K[0] * K[3] - K[1] * K[2], 0.0);
    const auto Ka = marine::catenary_stiffness(line, solve_catenary(line, X, Z));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(Ka[i], K[i], 1e-5 * scale) << i;
  }
  // In 3D: the force on the fairlead F(p) = H e_h − V e_z; its stiffness −∂F/∂p is symmetric
  // and positive semi-definite (transverse stiffness H/X > 0).
  const CatenaryLine line{600.0, 1000.0, 5e8, true, 0.0};
  auto force = [&](const Vec3& p) {
    const double X = std::hypot(p.x(), p.y());
    const CatenarySolution s = solve_catenary(line, X, p.z());
    return Vec3(-s.H * p.x() / X, -s.H * p.y() / X, -s.V);
  };
  const Vec3 p0(400.0, 380.0, 100.0);
  Eigen::Matrix3d K;
  for (int j = 0; j < 3; ++j) {
    Vec3 dp = Vec3::Zero();
    dp(j) = 1e-3;
    K.col(j) = -(force(p0 + dp) - force(p0 - dp)) / 2e-3;
  }
  EXPECT_LT((K - K.transpose()).norm(), 1e-5 * K.norm());
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(0.5 * (K + K.transpose())).eigenvalues();
  EXPECT_GT(ev.minCoeff(), 0.0);
}

TEST(Catenary, SlackLineHangsVerticallyOverTheTouchdown) {
  const CatenaryLine line{600.0, 1000.0, 5e8, true, 0.0};
  const CatenarySolution s = solve_catenary(line, 300.0, 100.0);  // X + Z < L
  EXPECT_EQ(s.regime, CatenarySolution::Regime::slack_vertical);
  EXPECT_EQ(s.H, 0.0);
  // Z = V/w + V²/(2 EA w): the weight of the hanging part, stretched.
  EXPECT_NEAR(s.V / line.weight + s.V * s.V / (2 * line.EA * line.weight), 100.0, 1e-9);
}

TEST(Catenary, SeabedFrictionReducesTheAnchorLoad) {
  CatenaryLine line{600.0, 1000.0, 5e7, true, 0.5};
  const CatenarySolution s = solve_catenary(line, 560.0, 100.0);
  ASSERT_TRUE(s.converged);
  ASSERT_GT(s.laid_length, 0.0);
  EXPECT_NEAR(s.anchor_H, std::max(s.H - line.friction * line.weight * s.laid_length, 0.0), 1e-9 * s.H);
  EXPECT_LT(s.anchor_H, s.H);
  const auto g = marine::catenary_geometry(line, s.H, s.V);
  EXPECT_NEAR(g[0], 560.0, 1e-7);
  EXPECT_NEAR(g[1], 100.0, 1e-7);
}

TEST(Catenary, ConvergesOverAWideSweepColdAndWarm) {
  int worst_warm = 0;
  for (bool seabed : {true, false}) {
    for (double EA : {1e6, 5e8, 1e12}) {
      const CatenaryLine line{500.0, 700.0, EA, seabed, 0.0};
      for (double Z : {5.0, 50.0, 200.0, 450.0}) {
        CatenarySolution prev;
        bool have = false;
        for (double X = 10.0; X <= 1.01 * std::sqrt(500.0 * 500.0 - Z * Z) + 5.0; X += 7.3) {
          const CatenarySolution cold = solve_catenary(line, X, Z);
          ASSERT_TRUE(cold.converged) << seabed << " " << EA << " " << X << " " << Z;
          if (cold.regime == CatenarySolution::Regime::touchdown || cold.regime == CatenarySolution::Regime::suspended) {
            const auto g = marine::catenary_geometry(line, cold.H, cold.V);
            EXPECT_NEAR(g[0], X, 1e-7 * 500.0);
            EXPECT_NEAR(g[1], Z, 1e-7 * 500.0);
          }
          if (have) {
            const CatenarySolution warm = solve_catenary(line, X, Z, &prev);
            ASSERT_TRUE(warm.converged);
            EXPECT_NEAR(warm.H, cold.H, 1e-6 * (cold.H + cold.V) + 1e-9);
            worst_warm = std::max(worst_warm, warm.iterations);
          }
          prev = cold;
          have = true;
        }
      }
    }
  }
  EXPECT_LE(worst_warm, 20);
}

// ---- the mooring module in a World ----

const plugin::Environment kEnv{};

void add(mbd::World& w, const std::string& module, const std::string& name, const plugin::Target& t,
         const plugin::Settings& s, const plugin::Environment& env = kEnv) {
  w.add_force(marine_registry().create_force(module, w, name, t, s, env));
}

plugin::Settings chain(const Vec3& fairlead, const Vec3& anchor, double L = 600.0) {
  plugin::Settings s;
  s.set("fairlead", point({0, 0}, fairlead));
  s.set("anchor", vec(anchor));
  s.set("length", num(L));
  s.set("weight", num(1000.0));
  s.set("EA", num(5e8));
  s.set("MBL", num(5e6));
  return s;
}

plugin::Settings without(const plugin::Settings& s, const std::string& key) {
  plugin::Settings out;
  for (const auto& [k, v] : s.all())
    if (k != key) out.set(k, v);
  return out;
}

TEST(MooringModule, PullsTheFairleadAndReportsTheLine) {
  const double m = 2e5;
  mbd::World w;
  w.add_multibody(mbd::Model(single_body(mbd::JointType::prismatic, Vec3::UnitX(), m, {1, 1, 1})));
  add(w, "mooring", "M", {}, chain(Vec3(-5.0, 0.0, 0.0), Vec3(-545.0, 0.0, -100.0)));
  Eigen::VectorXd x = w.initial_state(), qdd(1);
  w.accelerations(0.0, x, qdd);
  const CatenarySolution r = solve_catenary({600.0, 1000.0, 5e8, true, 0.0}, 540.0, 100.0);
  EXPECT_NEAR(qdd(0) * m, -r.H, 1e-6 * r.H);  // towards the anchor at −x
  auto obs = [&](const char* n) { return *plugin::observable(w.force("M"), n); };
  EXPECT_NEAR(obs("horizontal_tension"), r.H, 1e-9 * r.H);
  EXPECT_NEAR(obs("vertical_tension"), r.V, 1e-9 * r.V);
  EXPECT_NEAR(obs("fairlead_tension"), std::hypot(r.H, r.V), 1e-6);
  EXPECT_NEAR(obs("laid_length"), r.laid_length, 1e-9);
  EXPECT_NEAR(obs("utilisation"), std::hypot(r.H, r.V) / 5e6, 1e-12);
  EXPECT_EQ(obs("anchor_uplift_angle"), 0.0);
  EXPECT_FALSE(plugin::observable(w.force("M"), "nonsense").has_value());
}

TEST(MooringModule, LineBetweenTwoBodiesActsOnBoth) {
  const double m = 1e5;
  mbd::MultibodySpec a = single_body(mbd::JointType::prismatic, Vec3::UnitX(), m, {1, 1, 1});
  mbd::MultibodySpec b = a;
  b.name = "n";
  mbd::World w;
  w.add_multibody(mbd::Model(a));
  w.add_multibody(mbd::Model(b));
  plugin::Settings s = chain(Vec3::Zero(), Vec3::Zero(), 120.0);
  s.set("anchor_point", point({1, 0}, Vec3(-100.0, 0.0, 0.0)));
  add(w, "mooring", "M", {}, without(s, "anchor"));
  Eigen::VectorXd x = w.initial_state(), qdd(2);
  w.accelerations(0.0, x, qdd);
  const CatenarySolution r = solve_catenary({120.0, 1000.0, 5e8, false, 0.0}, 100.0, 0.0);
  EXPECT_NEAR(qdd(0) * m, -r.H, 1e-6 * r.H);
  EXPECT_NEAR(qdd(1) * m, r.H, 1e-6 * r.H);
  EXPECT_NEAR(r.V, 0.5 * 1000.0 * 120.0, 1e-6 * r.V);  // level ends share the weight
}

TEST(MooringModule, RejectsInconsistentSettings) {
  mbd::World w;
  w.add_multibody(mbd::Model(single_body(mbd::JointType::prismatic, Vec3::UnitX(), 1e5, {1, 1, 1})));
  auto fails = [&](plugin::Settings s, const char* needle, const plugin::Environment& env = kEnv) {
    try {
      add(w, "mooring", "M", {}, s, env);
      ADD_FAILURE() << "accepted; expected an error containing '" << needle << "'";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  plugin::Settings s = chain(Vec3::Zero(), Vec3(-500.0, 0.0, -100.0));
  s.set("mass_per_length", num(100.0));
  fails(s, "exactly one of 'weight'");
  s = chain(Vec3::Zero(), Vec3(-500.0, 0.0, -100.0));
  s.set("anchor_point", point({0, 0}, Vec3::Zero()));
  fails(s, "exactly one of 'anchor'");
  s = chain(Vec3::Zero(), Vec3(-500.0, 0.0, -100.0));
  s.set("seabed_z", num(-90.0));
  fails(s, "below the seabed");
  plugin::Environment sea;
  sea.sea.present = true;
  sea.sea.depth = 100.0;
  s = chain(Vec3::Zero(), Vec3(-500.0, 0.0, -100.0));
  s.set("seabed_z", num(-100.0));
  fails(s, "remove 'seabed_z'", sea);
  plugin::Settings q = without(chain(Vec3::Zero(), Vec3(-500.0, 0.0, -100.0)), "weight");
  q.set("mass_per_length", num(100.0));
  fails(q, "needs the volume-equivalent 'diameter'");
  q.set("diameter", num(1.0));
  fails(q, "the line floats");
  plugin::Environment weightless;
  weightless.gravity = 0.0;
  q.set("diameter", num(0.1));
  fails(q, "needs gravity", weightless);
}

TEST(MooringModule, SubmergedWeightFromMassAndDiameter) {
  const double mu = 150.0, dia = 0.12, rho = 1025.0, g = 9.80665;
  const double w_ref = (mu - rho * std::numbers::pi * dia * dia / 4.0) * g;
  mbd::World w;
  w.add_multibody(mbd::Model(single_body(mbd::JointType::prismatic, Vec3::UnitX(), 1e5, {1, 1, 1})));
  plugin::Settings q = without(chain(Vec3::Zero(), Vec3(-540.0, 0.0, -100.0)), "weight");
  q.set("mass_per_length", num(mu));
  q.set("diameter", num(dia));
  add(w, "mooring", "M", {}, q);
  Eigen::VectorXd x = w.initial_state(), qdd(1);
  w.accelerations(0.0, x, qdd);
  const CatenarySolution r = solve_catenary({600.0, w_ref, 5e8, true, 0.0}, 540.0, 100.0);
  EXPECT_NEAR(*plugin::observable(w.force("M"), "horizontal_tension"), r.H, 1e-9 * r.H);
}

// Two opposed lines: the horizontal stiffness from the reference solution, k = 2 ∂H/∂X|_Z.
double pair_stiffness(double L, double X, double Z) {
  const double h = 1e-2;
  return 2.0 * (reference(true, 1000.0, L, 5e8, X + h, Z).H - reference(true, 1000.0, L, 5e8, X - h, Z).H) / (2 * h);
}

void moor_pair(mbd::World& w, double X, double Z) {
  add(w, "mooring", "M1", {}, chain(Vec3(-5.0, 0.0, 0.0), Vec3(-5.0 - X, 0.0, -Z)));
  add(w, "mooring", "M2", {}, chain(Vec3(5.0, 0.0, 0.0), Vec3(5.0 + X, 0.0, -Z)));
}

TEST(MooringModule, MooredBoxOscillatesAtThePeriodOfItsMooringStiffness) {
  const double m = 1e6, X = 560.0, Z = 100.0;
  const double k = pair_stiffness(600.0, X, Z);
  const double T_ref = 2.0 * std::numbers::pi * std::sqrt(m / k);
  mbd::World w;
  w.add_multibody(mbd::Model(single_body(mbd::JointType::prismatic, Vec3::UnitX(), m, {1, 1, 1})));
  moor_pair(w, X, Z);
  solve::WorldSystem sys(w);
  solve::IntegratorOptions o;
  o.step = 0.01;
  auto integ = solve::make_integrator("rk4", sys, o);
  Eigen::VectorXd x0 = w.initial_state();
  x0(0) = 0.05;  // displaced 5 cm and released
  integ->reset(0.0, x0);
  std::vector<double> crossings;  // upward zero crossings of the velocity... of x
  double t = 0.0, prev = x0(0);
  while (crossings.size() < 4 && t < 10 * T_ref) {
    t += o.step;
    integ->advance(t);
    const double xn = integ->state()(0);
    if (prev < 0.0 && xn >= 0.0) crossings.push_back(t - o.step * xn / (xn - prev));
    prev = xn;
  }
  ASSERT_EQ(crossings.size(), 4u);
  const double T = (crossings[3] - crossings[0]) / 3.0;
  EXPECT_NEAR(T / T_ref, 1.0, 2e-3) << "T = " << T << " s, reference " << T_ref << " s";
  RecordProperty("period_ratio", std::to_string(T / T_ref));
}

TEST(MooringModule, MeanOffsetInSteadyWindIsWindForceOverMooringStiffness) {
  const double m = 1e6, X = 560.0, Z = 100.0, A = 200.0, U = 12.0, rho = 1.225;
  const double k = pair_stiffness(600.0, X, Z);
  const double F = 0.5 * rho * 1.0 * A * U * U;  // at rest the relative wind is the wind
  mbd::World w;
  w.add_multibody(mbd::Model(single_body(mbd::JointType::prismatic, Vec3::UnitX(), m, {1, 1, 1})));
  moor_pair(w, X, Z);
  plugin::Settings ws;
  ws.set("speed", num(U));
  ws.set("profile", sym("power_law"));
  ws.set("exponent", num(0.0));  // the same speed at every height
  ws.set("area", num(A));
  add(w, "wind", "W", body_target({0, 0}), ws);
  plugin::Settings ds;
  ds.set("linear", num(1.2 * std::sqrt(k * m)));
  add(w, "damper", "D", body_target({0, 0}), ds);
  solve::WorldSystem sys(w);
  solve::IntegratorOptions o;
  o.step = 0.02;
  auto integ = solve::make_integrator("rk4", sys, o);
  integ->reset(0.0, w.initial_state());
  integ->advance(20.0 * 2.0 * std::numbers::pi * std::sqrt(m / k));
  const double offset = integ->state()(0);
  EXPECT_NEAR(offset / (F / k), 1.0, 0.02) << "offset " << offset << " m, F/k " << F / k << " m";
  RecordProperty("offset_ratio", std::to_string(offset / (F / k)));
}

}  // namespace
}  // namespace scn::test
