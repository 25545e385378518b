// Hydrostatics of one free floating body at a 10 ms RK4 step.
//   BM_HydrostaticEvaluation/<hull>/<surface>  one force evaluation (World::update)
//   BM_HydrostaticStep/<hull>/<surface>        one RK4 step (4 evaluations + dynamics);
//                                              counter sim_s_per_s = speed against real time
//   BM_FloatingBody/<hull>/<surface>           the same body with the hydrodynamic module as
//                                              well (restoring from the hydrostatics): A∞,
//                                              the 6×6 radiation convolution over 60 s of
//                                              memory (50 ms history) and the excitation of
//                                              the sea's 100 components (always in the waves;
//                                              <surface> is the hydrostatics' clip); the coefficients are
//                                              the sphere's (sphere.h5) on both hulls, a
//                                              timing case, not a physical pairing
// Hulls: the 100 × 30 × 6 m box barge (12 triangles calm; 5 m panels, 688 triangles, under
// waves) and a UV sphere of radius 10 m with 5 000 triangles read from an OBJ file. Surface:
// calm, or incident JONSWAP waves (Hs 2 m, Tp 8 s, 100 components) evaluated at every vertex.
// Run: build/release/bench/marine/scn_bench_hydrostatic
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <scn/env/spec.hpp>
#include <scn/mbd/world.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/registry.hpp>
#include <scn/solve/integrator.hpp>
#include <scn/solve/system.hpp>

SCN_PLUGIN_DECLARE_STATIC(scn_forces);
SCN_PLUGIN_DECLARE_STATIC(scn_marine);

namespace {

using namespace scn;
constexpr double rho = 1025.0, pi = std::numbers::pi;

plugin::Registry& registry() {
  static plugin::Registry r = [] {
    plugin::Registry reg;
    reg.add_static("scn_forces", SCN_PLUGIN_STATIC_ENTRY(scn_forces));
    reg.add_static("scn_marine", SCN_PLUGIN_STATIC_ENTRY(scn_marine));
    return reg;
  }();
  return r;
}

const plugin::Environment& environment(bool waves) {
  static const auto make = [](bool w) {
    env::SeaSpec sea;
    sea.present = true;
    sea.depth = 30;
    if (w) {
      sea.waves.kind = env::WaveSpec::Kind::jonswap;
      sea.waves.height = 2;
      sea.waves.period = 8;
      sea.waves.components = 100;
      sea.waves.seed = 7;
    }
    return env::build_environment(sea, env::AirSpec{});
  };
  static const plugin::Environment calm = make(false), wavy = make(true);
  return waves ? wavy : calm;
}

// UV sphere, 2·nu·(nv−1) = 5 000 triangles, as an OBJ file.
std::string sphere_obj() {
  const double R = 10;
  const int nu = 50, nv = 51;
  const auto path = std::filesystem::temp_directory_path() / "scn_bench_sphere5000.obj";
  std::ofstream f(path);
  f << "v 0 0 " << -R << "\nv 0 0 " << R << "\n";
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = pi * j / nv, ph = 2 * pi * i / nu;
      f << "v " << R * std::sin(th) * std::cos(ph) << ' ' << R * std::sin(th) * std::sin(ph) << ' ' << -R * std::cos(th)
        << "\n";
    }
  auto at = [&](int i, int j) { return 3 + (j - 1) * nu + (i % nu); };
  for (int i = 0; i < nu; ++i) f << "f 1 " << at(i + 1, 1) << ' ' << at(i, 1) << "\n";
  for (int j = 1; j + 1 < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      f << "f " << at(i, j) << ' ' << at(i + 1, j) << ' ' << at(i + 1, j + 1) << "\n";
      f << "f " << at(i, j) << ' ' << at(i + 1, j + 1) << ' ' << at(i, j + 1) << "\n";
    }
  for (int i = 0; i < nu; ++i) f << "f 2 " << at(i, nv - 1) << ' ' << at(i + 1, nv - 1) << "\n";
  return path.string();
}

struct Floating {
  std::unique_ptr<mbd::World> world;
  Eigen::VectorXd x;
};

Floating make(bool mesh, bool waves, bool hydrodynamic = false) {
  Floating f;
  f.world = std::make_unique<mbd::World>();
  mbd::MultibodySpec s;
  s.name = "float";
  mbd::BodySpec b;
  b.name = "hull";
  b.mass = mesh ? rho * 2.0 / 3 * pi * 1000 : rho * 100 * 30 * 3;
  b.inertia = (mesh ? Eigen::Vector3d(4e7, 4e7, 4e7) : Eigen::Vector3d(7.2e8, 7.7e9, 8.4e9)).asDiagonal();
  s.bodies.push_back(b);
  mbd::JointSpec j;
  j.name = "J";
  j.type = mbd::JointType::free;
  j.parent = "world";
  j.child = "hull";
  s.joints.push_back(j);
  f.world->add_multibody(mbd::Model(s));
  plugin::Target t;
  t.kind = plugin::TargetKind::body;
  t.body = f.world->body("float", "hull");
  t.name = "hull";
  plugin::Settings hs;
  auto sym = [](const std::string& v) {
    plugin::Settings::Value x;
    x.kind = plugin::ValueKind::symbol;
    x.text = v;
    return x;
  };
  if (mesh) {
    static const std::string file = sphere_obj();
    hs.set("hull", sym("mesh"));
    hs.set("file", sym(file));
  } else {
    plugin::Settings::Value size;
    size.kind = plugin::ValueKind::vector3;
    size.vector = {100, 30, 6};
    hs.set("size", size);
    plugin::Settings::Value panel;
    panel.number = 5;
    if (waves) hs.set("panel", panel);
  }
  if (waves) hs.set("surface", sym("incident"));
  // With the hydrodynamic module the sea always has its waves (the excitation); `waves` then
  // chooses the hydrostatics' surface only: calm, or the incident wave.
  const plugin::Environment& env = environment(waves || hydrodynamic);
  f.world->add_force(registry().create_force("hydrostatic", *f.world, "H", t, hs, env));
  f.world->add_force(registry().create_force("gravity", *f.world, "G", {}, {}, env));
  if (hydrodynamic) {
    plugin::Settings ds;
    ds.set("file", sym(SCN_SPHERE_H5));
    ds.set("restoring", sym("off"));
    f.world->add_force(registry().create_force("hydrodynamic", *f.world, "D", t, ds, env));
  }
  f.x = f.world->initial_state();
  f.x(2) = 0.05;  // just off equilibrium, slightly heeled
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()));
  f.x(3) = q.w(), f.x(4) = q.x(), f.x(5) = q.y(), f.x(6) = q.z();
  return f;
}

void BM_HydrostaticEvaluation(benchmark::State& state) {
  Floating f = make(state.range(0) != 0, state.range(1) != 0);
  double t = 0;
  for (auto _ : state) {
    f.world->update(t, f.x);
    t += 1e-3;
    benchmark::ClobberMemory();
  }
}

void step(benchmark::State& state, bool hydrodynamic) {
  Floating f = make(state.range(0) != 0, state.range(1) != 0, hydrodynamic);
  solve::WorldSystem sys(*f.world);
  solve::IntegratorOptions o;
  o.step = 0.01;
  auto integ = solve::make_integrator("rk4", sys, o);
  integ->reset(0.0, f.x);
  double t = 0;
  for (auto _ : state) {
    t += 0.01;
    integ->advance(t);
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(0.01 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_HydrostaticStep(benchmark::State& state) { step(state, false); }
void BM_FloatingBody(benchmark::State& state) { step(state, true); }

void args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"mesh5000", "incident"});
  for (int mesh : {0, 1})
    for (int waves : {0, 1}) b->Args({mesh, waves});
}

BENCHMARK(BM_HydrostaticEvaluation)->Apply(args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HydrostaticStep)->Apply(args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FloatingBody)->Apply(args)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
