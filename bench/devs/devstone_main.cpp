// DEVStone driver. Prints model-build time, simulation time, transition and event counts
// and events per second, as a table or (--json) as one JSON object.
//
//   scn-devstone --model HI --width 300 --depth 300 [--json] [--repeat N]
//
// With --repeat N the model is built and simulated N times and the medians are reported.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scn/devs/devstone.hpp"
#include "scn/devs/simulator.hpp"

namespace ds = scn::devs::devstone;
using Clock = std::chrono::steady_clock;

namespace {

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "scn-devstone: " << why
            << "\nusage: scn-devstone --model LI|HI|HO|HOmod --width W --depth D [--json] [--repeat N]\n";
  std::exit(2);
}

int to_int(const std::string& flag, const char* text) {
  char* end = nullptr;
  long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 1 || v > 100000) usage(flag + " takes a whole number >= 1");
  return static_cast<int>(v);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string model;
  int width = 0;
  int depth = 0;
  int repeat = 1;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--model") model = value();
    else if (a == "--width") width = to_int(a, value());
    else if (a == "--depth") depth = to_int(a, value());
    else if (a == "--repeat") repeat = to_int(a, value());
    else if (a == "--json") json = true;
    else usage("unknown argument '" + a + "'");
  }
  if (model.empty() || width == 0 || depth == 0) usage("--model, --width and --depth are required");

  ds::Shape shape{};
  try {
    shape = ds::parse_shape(model);
  } catch (const std::exception& e) {
    usage(e.what());
  }

  std::vector<double> build_s;
  std::vector<double> sim_s;
  scn::devs::RunStatistics stats;
  std::uint64_t atomics = 0;
  std::uint64_t gen_internal = 0;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = Clock::now();
    scn::devs::Simulator sim(ds::make(shape, width, depth));
    atomics = sim.atomic_count() - 1;
    auto t1 = Clock::now();
    sim.run();
    auto t2 = Clock::now();
    build_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    sim_s.push_back(std::chrono::duration<double>(t2 - t1).count());
    stats = sim.statistics();
    gen_internal = static_cast<const scn::devs::Atomic&>(sim.root().component("generator")).counts().internal;
  }
  const std::uint64_t internal = stats.transitions.internal + stats.transitions.confluent - gen_internal;
  const std::uint64_t external = stats.transitions.external + stats.transitions.confluent;
  const double build = median(build_s);
  const double simulation = median(sim_s);
  const double eps = simulation > 0 ? static_cast<double>(stats.events) / simulation : 0.0;
  const ds::Expected want = ds::expected(shape, width, depth);
  const bool ok = internal == want.internal_transitions && external == want.external_transitions &&
                  stats.events == want.events && atomics == want.atomics;

  if (json) {
    nlohmann::json j = {{"model", model},
                        {"width", width},
                        {"depth", depth},
                        {"repeat", repeat},
                        {"atomics", atomics},
                        {"internal_transitions", internal},
                        {"external_transitions", external},
                        {"events", stats.events},
                        {"steps", stats.steps},
                        {"build_seconds", build},
                        {"simulation_seconds", simulation},
                        {"events_per_second", eps},
                        {"matches_closed_form", ok}};
    std::cout << j.dump() << "\n";
  } else {
    std::printf("DEVStone %s  width %d  depth %d  (median of %d)\n", model.c_str(), width, depth, repeat);
    std::printf("  %-24s %14llu\n", "atomic models", static_cast<unsigned long long>(atomics));
    std::printf("  %-24s %14llu\n", "internal transitions", static_cast<unsigned long long>(internal));
    std::printf("  %-24s %14llu\n", "external transitions", static_cast<unsigned long long>(external));
    std::printf("  %-24s %14llu\n", "events", static_cast<unsigned long long>(stats.events));
    std::printf("  %-24s %14llu\n", "steps", static_cast<unsigned long long>(stats.steps));
    std::printf("  %-24s %14.6f\n", "build seconds", build);
    std::printf("  %-24s %14.6f\n", "simulation seconds", simulation);
    std::printf("  %-24s %14.3e\n", "events per second", eps);
    std::printf("  %-24s %14s\n", "closed-form counts", ok ? "match" : "DIFFER");
  }
  return ok ? 0 : 1;
}
