// Mooring benchmarks:
//   BM_CatenaryCold   one solve from the Peyrot–Goulois estimate (touch-down and suspended lines)
//   BM_CatenaryWarm   one solve warm-started from the previous one, the fairlead moving 1 cm
//                     per solve (what an integrator step asks for)
//   BM_MooredBody8Lines  a 10 000 t box on 8 chain lines, free in 6 DOF, RK4 at 10 ms, with a
//                     linear heave/roll/pitch restoring in place of hydrostatics and linear
//                     damping; counter realtime_factor = simulated time / wall time.
//   BM_MooredBody8LumpedLines  the same with `model = lumped`, 20 segments per line (115 kg/m,
//                     d = 0.14 m: about the same submerged weight).
//   BM_MooredBody8LinesInWaves  the catenary case in a sea: gravity and the exact hydrostatic
//                     module on the box (5 m panels) clipped by a JONSWAP sea (Hs 2 m, Tp 8 s,
//                     100 components, 30° off the bow) instead of the linear stand-in.
// Run: build/release/bench/marine/scn_bench_marine
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <numbers>
#include <vector>

#include <scn/env/spec.hpp>
#include <scn/mbd/forces.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/registry.hpp>
#include <scn/solve/integrator.hpp>
#include <scn/solve/system.hpp>

#include "catenary.hpp"

SCN_PLUGIN_DECLARE_STATIC(scn_marine);
SCN_PLUGIN_DECLARE_STATIC(scn_forces);

namespace {

using namespace scn;
using marine::CatenaryLine;
using marine::CatenarySolution;

const CatenaryLine kChain{600.0, 1000.0, 5e8, true, 0.0};

void BM_CatenaryCold(benchmark::State& state) {
  std::vector<std::pair<double, double>> geo;
  for (int i = 0; i < 64; ++i) geo.emplace_back(520.0 + i, 100.0 + 0.1 * i);  // touch-down to lifted anchor
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [X, Z] = geo[k++ & 63];
    benchmark::DoNotOptimize(marine::solve_catenary(kChain, X, Z));
  }
}
BENCHMARK(BM_CatenaryCold);

void BM_CatenaryWarm(benchmark::State& state) {
  CatenarySolution s = marine::solve_catenary(kChain, 560.0, 100.0);
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0;
    const double X = 560.0 + 5.0 * std::sin(t * 2e-3), Z = 100.0 + 0.5 * std::cos(t * 2e-3);  // ≈1 cm per solve
    s = marine::solve_catenary(kChain, X, Z, &s);
    benchmark::DoNotOptimize(s);
  }
  state.counters["iterations_per_solve"] = s.iterations;
}
BENCHMARK(BM_CatenaryWarm);

// Linear hydrostatic stand-in: F_z = −k_z (z − z0) + F0, restoring couple k_r (z_b × z_w).
class Restoring final : public mbd::ForceElement {
 public:
  Restoring(mbd::BodyRef b, double kz, double F0, double kr) : ForceElement("restoring"), b_(b), kz_(kz), F0_(F0), kr_(kr) {}

 private:
  void do_apply(const mbd::World& w, double, mbd::ForceAccumulator& acc) override {
    const mbd::Vec3 p = w.body_position(b_);
    acc.add_force_at_world_point(b_, mbd::Vec3(0.0, 0.0, F0_ - kz_ * p.z()), p);
    acc.add_world_torque(b_, kr_ * mbd::Vec3(w.body_rotation(b_).col(2)).cross(mbd::Vec3::UnitZ()));
  }
  mbd::BodyRef b_;
  double kz_, F0_, kr_;
};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

plugin::Settings::Value num(double v) {
  plugin::Settings::Value x;
  x.number = v;
  return x;
}

plugin::Environment sea_environment() {
  env::SeaSpec sea;
  sea.present = true;
  sea.depth = 100;
  sea.waves.kind = env::WaveSpec::Kind::jonswap;
  sea.waves.height = 2;
  sea.waves.period = 8;
  sea.waves.heading = 30.0 * std::numbers::pi / 180.0;
  sea.waves.components = 100;
  sea.waves.seed = 7;
  return env::build_environment(sea, env::AirSpec{});
}

void moored_body(benchmark::State& state, int segments, bool waves = false) {
  plugin::Registry reg;
  reg.add_static("scn_marine", SCN_PLUGIN_STATIC_ENTRY(scn_marine));
  reg.add_static("scn_forces", SCN_PLUGIN_STATIC_ENTRY(scn_forces));
  const plugin::Environment env = waves ? sea_environment() : plugin::Environment{};
  const double m = 1e7, Lx = 100.0, By = 30.0, Dz = 8.0;
  mbd::MultibodySpec spec;
  spec.name = "barge";
  mbd::BodySpec b;
  b.name = "B";
  b.mass = m;
  b.inertia = mbd::Vec3(m / 12 * (By * By + Dz * Dz), m / 12 * (Lx * Lx + Dz * Dz), m / 12 * (Lx * Lx + By * By)).asDiagonal();
  spec.bodies.push_back(b);
  mbd::JointSpec j;
  j.name = "free";
  j.type = mbd::JointType::free;
  j.child = "B";
  spec.joints.push_back(j);
  mbd::World w;
  w.add_multibody(mbd::Model(spec));
  const mbd::BodyRef body{0, 0};
  double F0 = 0.0;
  for (int i = 0; i < 8; ++i) {  // two lines from each corner, 15° apart
    const double sx = i & 2 ? 1 : -1, sy = i & 4 ? 1 : -1;
    const double az = std::atan2(sy, sx) + (i & 1 ? 0.13 : -0.13);
    const mbd::Vec3 fl(sx * Lx / 2, sy * By / 2, 0.0);
    plugin::Settings s;
    plugin::Settings::Value f;
    f.kind = plugin::ValueKind::reference;
    f.point.body = body;
    f.point.position = {fl.x(), fl.y(), fl.z()};
    s.set("fairlead", f);
    plugin::Settings::Value a;
    a.kind = plugin::ValueKind::vector3;
    a.vector = {fl.x() + 560.0 * std::cos(az), fl.y() + 560.0 * std::sin(az), -100.0};
    s.set("anchor", a);
    s.set("length", num(600.0));
    s.set("EA", num(5e8));
    if (segments > 0) {
      s.set("mass_per_length", num(115.0));
      s.set("diameter", num(0.14));
      plugin::Settings::Value model;
      model.kind = plugin::ValueKind::symbol;
      model.text = "lumped";
      s.set("model", model);
      s.set("segments", num(segments));
    } else {
      s.set("weight", num(1000.0));
    }
    w.add_force(reg.create_force("mooring", w, "M" + std::to_string(i), {}, s, env));
    F0 += marine::solve_catenary(kChain, 560.0, 100.0).V;
  }
  const double rho_g = 1025.0 * 9.80665;
  plugin::Target t;
  t.kind = plugin::TargetKind::body;
  t.body = body;
  t.name = "B";
  if (waves) {
    // Floating with the fairleads (body origin) on the level: draft T carries the mass and the lines' pull.
    const double T = (m * env.gravity + F0) / (rho_g * Lx * By);
    plugin::Settings h;
    plugin::Settings::Value v;
    v.kind = plugin::ValueKind::vector3;
    v.vector = {Lx, By, Dz};
    h.set("size", v);
    v.vector = {0.0, 0.0, Dz / 2 - T};
    h.set("centre", v);
    plugin::Settings::Value sym;
    sym.kind = plugin::ValueKind::symbol;
    sym.text = "incident";
    h.set("surface", sym);
    h.set("panel", num(5.0));
    w.add_force(reg.create_force("hydrostatic", w, "H", t, h, env));
    w.add_force(reg.create_force("gravity", w, "G", {}, {}, env));
  } else {
    w.add_force(std::make_unique<Restoring>(body, rho_g * Lx * By, F0, rho_g * Lx * By * By * By / 12.0));
  }
  plugin::Settings d;
  d.set("linear", num(2e5));
  d.set("angular", num(1e8));
  w.add_force(reg.create_force("damper", w, "D", t, d, env));

  solve::WorldSystem sys(w);
  solve::IntegratorOptions o;
  o.step = 0.01;
  auto integ = solve::make_integrator("rk4", sys, o);
  Eigen::VectorXd x0 = w.initial_state();
  x0(0) = 3.0;  // offset 3 m in surge and released
  const double horizon = waves ? 60.0 : 600.0;  // s simulated per iteration
  double wall = 0.0, cpu = 0.0;
  for (auto _ : state) {
    integ->reset(0.0, x0);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_seconds();
    integ->advance(horizon);
    cpu += thread_cpu_seconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(integ->state());
  }
  // Against the thread's CPU time (one core, whatever else the machine runs) and the wall clock.
  state.counters["realtime_factor"] = horizon * static_cast<double>(state.iterations()) / cpu;
  state.counters["realtime_factor_wall"] = horizon * static_cast<double>(state.iterations()) / wall;
  state.counters["steps_per_s"] = benchmark::Counter(horizon / o.step * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
void BM_MooredBody8Lines(benchmark::State& state) { moored_body(state, 0); }
BENCHMARK(BM_MooredBody8Lines)->Unit(benchmark::kMillisecond);
void BM_MooredBody8LumpedLines(benchmark::State& state) { moored_body(state, 20); }
BENCHMARK(BM_MooredBody8LumpedLines)->Unit(benchmark::kMillisecond);
void BM_MooredBody8LinesInWaves(benchmark::State& state) { moored_body(state, 0, true); }
BENCHMARK(BM_MooredBody8LinesInWaves)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
