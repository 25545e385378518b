// Hydrodynamic/<radiation>/<memory_step ms>: one floating body (the sphere of radius 5 m,
// BEMIO file) on a free joint with gravity and the hydrodynamic module — A∞ added inertia,
// radiation over 60 s of memory (convolution of the file's 6×6 kernel, or its state-space
// realisation), restoring and irregular excitation (100 components of a Pierson–Moskowitz
// sea, Hs 2 m, Tp 8 s, fixed seed) — advanced by RK4 at a 10 ms step.
// One iteration = one step. Counter `realtime` = simulated seconds per wall-clock second.
//   build/release/bench/marine/scn_bench_hydrodynamic
#include <scn/mbd/forces.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/registry.hpp>
#include <scn/solve/integrator.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

SCN_PLUGIN_DECLARE_STATIC(scn_marine);

namespace {

using namespace scn;

class IrregularSea final : public plugin::WaveField {
 public:
  IrregularSea(double hs, double tp, int n, double g) {
    std::mt19937 rng(20261216);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
    const double wp = 2.0 * M_PI / tp, w0 = 0.3, w1 = 3.0, dw = (w1 - w0) / n;
    for (int i = 0; i < n; ++i) {
      const double w = w0 + (i + 0.5) * dw;
      // Pierson–Moskowitz: S(ω) = (5/16) Hs² ωp⁴ ω⁻⁵ exp(−(5/4)(ωp/ω)⁴).
      const double S = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(w, -5) * std::exp(-1.25 * std::pow(wp / w, 4));
      c_.push_back({std::sqrt(2.0 * S * dw), w, w * w / g, 0.0, phase(rng)});
    }
  }
  const std::vector<Component>& components() const override { return c_; }
  double elevation(double, double, double) const override { return 0.0; }
  plugin::Point3 velocity(const plugin::Point3&, double) const override { return {0, 0, 0}; }
  plugin::Point3 acceleration(const plugin::Point3&, double) const override { return {0, 0, 0}; }
  double dynamic_pressure(const plugin::Point3&, double) const override { return 0.0; }

 private:
  std::vector<Component> c_;
};

void Hydrodynamic(benchmark::State& state, const char* radiation) {
  plugin::Registry reg;
  reg.add_static("scn_marine", SCN_PLUGIN_STATIC_ENTRY(scn_marine));
  plugin::Environment env;
  env.sea.present = true;
  env.sea.density = 1000.0;
  env.sea.waves = std::make_shared<IrregularSea>(2.0, 8.0, 100, env.gravity);
  mbd::World world;
  const double volume = 2.0 / 3.0 * M_PI * 125.0, mass = 1000.0 * volume;
  mbd::MultibodySpec spec;
  spec.name = "float";
  spec.bodies.push_back({"sphere", mass, mbd::Vec3(0, 0, -2), (0.4 * mass * 25.0) * mbd::Mat3::Identity(), {}});
  mbd::JointSpec j;
  j.name = "free";
  j.type = mbd::JointType::free;
  j.parent = "world";
  j.child = "sphere";
  spec.joints.push_back(j);
  world.add_multibody(mbd::Model(spec));
  world.add_force(std::make_unique<mbd::Gravity>(mbd::Vec3(0, 0, -env.gravity)));
  plugin::Settings s;
  plugin::Settings::Value v;
  v.kind = plugin::ValueKind::symbol;
  v.text = SCN_SPHERE_H5;
  s.set("file", v);
  v.kind = plugin::ValueKind::symbol;
  v.text = radiation;
  s.set("radiation", v);
  plugin::Settings::Value ms;
  ms.number = 1e-3 * static_cast<double>(state.range(0));
  s.set("memory_step", ms);
  plugin::Target t;
  t.kind = plugin::TargetKind::body;
  t.body = {0, 0};
  world.add_force(reg.create_force("hydrodynamic", world, "hydro", t, s, env));
  solve::WorldSystem sys(world);
  solve::IntegratorOptions o;
  o.step = 0.01;
  auto integ = solve::make_integrator("rk4", sys, o);
  integ->reset(0.0, world.initial_state());
  integ->advance(60.0);  // a full memory
  double time = integ->time();
  for (auto _ : state) {
    time += 0.01;
    integ->advance(time);
    benchmark::DoNotOptimize(integ->state().data());
  }
  state.counters["realtime"] = benchmark::Counter(0.01 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["heave_m"] = integ->state()(2);
}

BENCHMARK_CAPTURE(Hydrodynamic, convolution, "convolution")->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Hydrodynamic, state_space, "state_space")->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Hydrodynamic, no_radiation, "off")->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
