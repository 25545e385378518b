// The wind field (engine/env) against ISO 19901-1 / DNV-RP-C205 formulas written out here, and
// the wind module's force on projected areas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include <scn/env/wind.hpp>

#include "marine_support.hpp"

namespace scn::test {
namespace {

using env::WindSpec;
using mbd::Vec3;

// ISO 19901-1 (NPD) profile with the gust reduction, from the standard's formulas.
double iso_speed(double U0, double z, double t) {
  const double C = 5.73e-2 * std::sqrt(1.0 + 0.148 * U0);
  const double Iu = 0.06 * (1.0 + 0.043 * U0) * std::pow(z / 10.0, -0.22);
  return U0 * (1.0 + C * std::log(z / 10.0)) * (1.0 - 0.41 * Iu * std::log(t / 3600.0));
}

// NPD (Frøya) spectrum, m²/s² per Hz.
double froya(double f, double U0, double z) {
  const double n = 0.468;
  const double ft = 172.0 * f * std::pow(z / 10.0, 2.0 / 3.0) * std::pow(U0 / 10.0, -0.75);
  return 320.0 * std::pow(U0 / 10.0, 2) * std::pow(z / 10.0, 0.45) / std::pow(1.0 + std::pow(ft, n), 5.0 / (3.0 * n));
}

WindSpec npd(double U0, double t_avg = 3600.0) {
  WindSpec s;
  s.profile = WindSpec::Profile::npd;
  s.speed = U0;
  s.averaging_time = t_avg;
  return s;
}

TEST(WindProfile, MatchesIsoFormulaAt10_50_100m) {
  for (double U0 : {10.0, 25.0, 40.0}) {
    for (double t : {3600.0, 600.0, 60.0, 3.0}) {
      const env::ProfileWindField f(npd(U0, t), 0.0);
      for (double z : {10.0, 50.0, 100.0}) EXPECT_NEAR(f.mean_speed(z), iso_speed(U0, z, t), 1e-12 * U0) << z;
    }
  }
  EXPECT_DOUBLE_EQ(env::npd_mean_speed(30.0, 10.0), 30.0);  // the reference point
  // The field blows along its heading, horizontally, measured from the still-water level.
  WindSpec s = npd(20.0, 600.0);
  s.heading = std::numbers::pi / 3.0;
  const auto field = env::make_wind_field(s, -5.0);
  const auto v = field->velocity({0.0, 0.0, 45.0}, 12.0);
  const double U = iso_speed(20.0, 50.0, 600.0);
  EXPECT_NEAR(v[0], U * 0.5, 1e-12 * U);
  EXPECT_NEAR(v[1], U * std::sqrt(3.0) / 2.0, 1e-12 * U);
  EXPECT_EQ(v[2], 0.0);
}

TEST(WindProfile, PowerLaw) {
  WindSpec s;
  s.profile = WindSpec::Profile::power_law;
  s.speed = 15.0;
  s.exponent = 0.12;
  const env::ProfileWindField f(s, 0.0);
  for (double z : {10.0, 50.0, 100.0}) EXPECT_NEAR(f.mean_speed(z), 15.0 * std::pow(z / 10.0, 0.12), 1e-12);
}

// ∫ S df over the field's frequency range, Simpson's rule in ln f.
double spectrum_integral(double U0, double z) {
  const double a = std::log(env::kGustMinFrequency), b = std::log(env::kGustMaxFrequency);
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double fr = std::exp(a + (b - a) * i / n);
    sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * froya(fr, U0, z) * fr;
  }
  return sum * (b - a) / (3.0 * n);
}

TEST(WindGust, VarianceMatchesTheIntegralOfTheSpectrum) {
  WindSpec s = npd(25.0);
  s.gust = true;
  s.seed = 11;
  const env::ProfileWindField f(s, 0.0);
  for (double z : {10.0, 60.0}) {
    // The harmonics' variance Σ a_i²/2 = Σ S(f_i) Δf_i against the integral...
    double harmonic = 0.0;
    for (const auto& h : f.harmonics()) harmonic += froya(h.frequency, 25.0, z) * h.width;
    const double integral = spectrum_integral(25.0, z);
    EXPECT_NEAR(harmonic / integral, 1.0, 0.01) << "z = " << z;
    // ...and the variance of the record itself (50 h at 2 s, long against the lowest period, 600 s).
    double sum = 0.0, sum2 = 0.0;
    const int samples = 90000;
    for (int i = 0; i < samples; ++i) {
      const double u = f.gust(z, 2.0 * i);
      sum += u;
      sum2 += u * u;
    }
    const double mean = sum / samples, var = sum2 / samples - mean * mean;
    EXPECT_NEAR(var / integral, 1.0, 0.05) << "z = " << z << ": variance " << var << ", ∫S df " << integral;
    EXPECT_NEAR(mean, 0.0, 0.05 * std::sqrt(integral));
    RecordProperty("z" + std::to_string(static_cast<int>(z)) + "_harmonic_ratio", std::to_string(harmonic / integral));
    RecordProperty("z" + std::to_string(static_cast<int>(z)) + "_record_ratio", std::to_string(var / integral));
  }
}

TEST(WindGust, SameSeedSameBytes) {
  WindSpec s = npd(20.0);
  s.gust = true;
  s.seed = 42;
  auto sample = [](const WindSpec& spec) {
    const auto f = env::make_wind_field(spec, 0.0);
    std::vector<double> out;
    for (int i = 0; i < 1000; ++i) {
      const auto v = f->velocity({1.0, 2.0, 30.0}, 0.37 * i);
      out.insert(out.end(), v.begin(), v.end());
    }
    return out;
  };
  const auto a = sample(s), b = sample(s);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  s.seed = 43;
  EXPECT_NE(std::memcmp(a.data(), sample(s).data(), a.size() * sizeof(double)), 0);
}

TEST(WindSpecCheck, RejectsBadValues) {
  WindSpec s = npd(20.0, 600.0);
  s.gust = true;
  EXPECT_THROW(env::make_wind_field(s), std::invalid_argument);  // gust takes the 1-hour mean
  EXPECT_THROW(env::make_wind_field(npd(-1.0)), std::invalid_argument);
  EXPECT_THROW(env::make_wind_field(npd(10.0, 7200.0)), std::invalid_argument);
  EXPECT_EQ(env::make_wind_field(WindSpec{}), nullptr);  // no profile: still air
}

// ---- the wind module ----

const plugin::Environment kEnv{};

// A free body at the origin, identity orientation, with a box shape; gravity off.
struct Plate {
  double m = 500.0;
  Vec3 I{100.0, 200.0, 300.0};
  mbd::World w;
  explicit Plate(const Vec3& size) {
    mbd::Shape shape;
    shape.kind = mbd::Shape::Kind::box;
    shape.size = size;
    w.add_multibody(mbd::Model(single_body(mbd::JointType::free, Vec3::UnitZ(), m, I, shape)));
  }
  // Force and torque (world = body axes here) from the accelerations at rest.
  std::pair<Vec3, Vec3> wrench(const Eigen::VectorXd& x) {
    Eigen::VectorXd qdd(6);
    w.accelerations(0.0, x, qdd);
    return {m * qdd.tail<3>(), I.asDiagonal() * qdd.head<3>()};
  }
};

plugin::Settings steady(double U, double heading) {
  plugin::Settings s;
  s.set("speed", num(U));
  s.set("heading", num(heading));
  s.set("profile", sym("power_law"));
  s.set("exponent", num(0.0));
  return s;
}

TEST(WindModule, ForceOnAPlateNormalToTheWindAndAt30Degrees) {
  const double U = 20.0, rho = 1.225, Cs = 1.0;
  const Vec3 size(0.02, 4.0, 3.0);  // a plate normal to x
  for (double deg : {0.0, 30.0}) {
    const double th = deg * std::numbers::pi / 180.0;
    Plate p(size);
    p.w.add_force(marine_registry().create_force("wind", p.w, "W", body_target({0, 0}), steady(U, th), kEnv));
    Eigen::VectorXd x = p.w.initial_state();
    const auto [F, n] = p.wrench(x);
    // Projected area normal to the wind: the face times cos θ plus the edge times sin θ.
    const double A = std::cos(th) * size.y() * size.z() + std::sin(th) * size.x() * size.z();
    const double Fm = 0.5 * rho * Cs * A * U * U;
    EXPECT_NEAR(F.x(), Fm * std::cos(th), 1e-9 * Fm) << deg;
    EXPECT_NEAR(F.y(), Fm * std::sin(th), 1e-9 * Fm) << deg;
    EXPECT_NEAR(F.z(), 0.0, 1e-9 * Fm);
    EXPECT_NEAR(n.norm(), 0.0, 1e-9 * Fm);  // at the centre of mass: no moment
    EXPECT_NEAR(*plugin::observable(p.w.force("W"), "projected_area"), A, 1e-12);
    EXPECT_NEAR(*plugin::observable(p.w.force("W"), "wind_force"), Fm, 1e-9 * Fm);
  }
}

TEST(WindModule, CentreOfPressureAboveTheCentreOfMassMakesAMoment) {
  const double U = 15.0;
  Plate p(Vec3(0.02, 4.0, 3.0));
  plugin::Settings s = steady(U, 0.0);
  s.set("centre", point({0, 0}, Vec3(0.0, 0.0, 2.0)));
  s.set("coefficient", num(1.2));
  p.w.add_force(marine_registry().create_force("wind", p.w, "W", body_target({0, 0}), s, kEnv));
  const auto [F, n] = p.wrench(p.w.initial_state());
  const double Fm = 0.5 * 1.225 * 1.2 * 12.0 * U * U;
  EXPECT_NEAR(F.x(), Fm, 1e-9 * Fm);
  EXPECT_NEAR(n.y(), 2.0 * Fm, 1e-9 * Fm);  // r × F = (0, 0, 2) × (F, 0, 0)
}

TEST(WindModule, ForceActsOnTheRelativeWind) {
  Plate p(Vec3(0.02, 4.0, 3.0));
  p.w.add_force(marine_registry().create_force("wind", p.w, "W", body_target({0, 0}), steady(10.0, 0.0), kEnv));
  Eigen::VectorXd x = p.w.initial_state();
  x.tail<3>() = Vec3(4.0, 0.0, 0.0);  // drifting downwind at 4 m/s
  const auto [F, n] = p.wrench(x);
  EXPECT_NEAR(F.x(), 0.5 * 1.225 * 12.0 * 6.0 * 6.0, 1e-9);
  x.tail<3>() = Vec3(10.0, 0.0, 0.0);  // with the wind: nothing
  EXPECT_NEAR(p.wrench(x).first.norm(), 0.0, 1e-12);
}

TEST(WindModule, WindFromTheEnvironmentIsTheSameField) {
  WindSpec spec = npd(18.0, 600.0);
  spec.heading = 0.4;
  plugin::Environment env;
  env.air.wind = env::make_wind_field(spec);
  env.air.density = 1.2;
  plugin::Settings area;
  area.set("size", vec(mbd::Vec3(10.0, 5.0, 8.0)));
  Plate a(Vec3::Zero()), b(Vec3::Zero());  // no shape size in the model: the size setting
  a.w.add_force(marine_registry().create_force("wind", a.w, "W", body_target({0, 0}), area, env));
  plugin::Settings own = area;
  own.set("speed", num(18.0));
  own.set("heading", num(0.4));
  own.set("averaging_time", num(600.0));
  plugin::Environment still;
  still.air.density = 1.2;
  b.w.add_force(marine_registry().create_force("wind", b.w, "W", body_target({0, 0}), own, still));
  const auto x = a.w.initial_state();
  EXPECT_EQ((a.wrench(x).first - b.wrench(x).first).norm(), 0.0);
  // Both at once is an error, and so is a body without a size.
  EXPECT_THROW(a.w.add_force(marine_registry().create_force("wind", a.w, "W2", body_target({0, 0}), own, env)),
               std::exception);
  EXPECT_THROW(a.w.add_force(marine_registry().create_force("wind", a.w, "W3", body_target({0, 0}), steady(5, 0), kEnv)),
               std::exception);
}

TEST(WindModule, OnlyThePartAboveTheWaterCatchesWind) {
  plugin::Environment env;
  env.sea.present = true;
  env.sea.level = 0.0;
  Plate p(Vec3(20.0, 10.0, 6.0));  // centre at z = 0: half the box above the water
  p.w.add_force(marine_registry().create_force("wind", p.w, "W", body_target({0, 0}), steady(10.0, 0.0), env));
  const auto [F, n] = p.wrench(p.w.initial_state());
  const double Fm = 0.5 * 1.225 * 1.0 * (10.0 * 3.0) * 100.0;
  EXPECT_NEAR(F.x(), Fm, 1e-9 * Fm);
  EXPECT_NEAR(n.y(), 1.5 * Fm, 1e-9 * Fm);  // at the middle of the freeboard, 1.5 m up
}

}  // namespace
}  // namespace scn::test
