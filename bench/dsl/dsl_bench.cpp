// Parse + resolve + all lint checks, as `scn lint` runs them.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "generate.hpp"
#include "scn/dsl/frontend.hpp"

namespace {

scn::dsl::LoadOptions options() {
  scn::dsl::LoadOptions o;
  o.stdlib_dir = SCN_SOURCE_DIR "/stdlib";
  return o;
}

void BM_Generated(benchmark::State& state) {
  const std::string text = scn::bench::generate_scenario(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto r = scn::dsl::load_text("generated.scn", text, options());
    if (r.diagnostics.error_count() != 0) throw std::runtime_error("generated scenario has errors");
    benchmark::DoNotOptimize(r);
  }
  state.counters["actions"] = static_cast<double>(state.range(0));
  state.counters["bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_Generated)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// Parse + resolve only, to separate the checks' share.
void BM_GeneratedResolveOnly(benchmark::State& state) {
  const std::string text = scn::bench::generate_scenario(static_cast<int>(state.range(0)));
  scn::dsl::LoadOptions o = options();
  o.run_checks = false;
  for (auto _ : state) {
    auto r = scn::dsl::load_text("generated.scn", text, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_GeneratedResolveOnly)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_Example(benchmark::State& state, const char* file) {
  for (auto _ : state) {
    auto r = scn::dsl::load_file(std::string(SCN_SOURCE_DIR "/examples/") + file, options());
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK_CAPTURE(BM_Example, two_link_arm, "two_link_arm.scn")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Example, double_pendulum, "double_pendulum.scn")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
