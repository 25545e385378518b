// Sparse schedule: n atomics on a ring, each with its own random time advances (a seeded
// xorshift generator per model), so about one model is imminent per step and it influences
// one neighbour. DEVStone fires everything at t = 0 and so measures routing; this measures
// the scheduler. Prints nanoseconds per transition for each n, and that figure over log2 n.
//
//   scn-devs-sparse [--steps S] [--json] [n ...]      (default n: 100 1000 10000 100000 1000000)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scn/devs/devs.hpp"

using namespace scn::devs;
using Clock = std::chrono::steady_clock;

namespace {

class Node final : public Atomic {
 public:
  Node(std::string name, std::uint64_t seed) : Atomic(std::move(name)), rng_(seed | 1) {
    sigma_ = draw();
  }
  InPort<int> in{*this, "in"};
  OutPort<int> out{*this, "out"};

 private:
  double draw() {  // xorshift64*: uniform in (0, 1]
    rng_ ^= rng_ >> 12;
    rng_ ^= rng_ << 25;
    rng_ ^= rng_ >> 27;
    return static_cast<double>((rng_ * 2685821657736338717ULL) >> 11) * 0x1.0p-53 + 0x1.0p-53;
  }
  void delta_int() override { sigma_ = draw(); }
  void delta_ext(Time e) override { sigma_ = std::max(0.0, sigma_ - e) + 0.5 * draw(); }
  void output() override { out.emit(1); }
  Time ta() const override { return sigma_; }
  std::uint64_t rng_;
  Time sigma_;
};

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t steps = 2'000'000;
  bool json = false;
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) {
    const std::string a(argv[i]);
    if (a == "--json") json = true;
    else if (a == "--steps" && i + 1 < argc) steps = std::strtoull(argv[++i], nullptr, 10);
    else if (std::atoi(a.c_str()) > 1) sizes.push_back(std::atoi(a.c_str()));
    else {
      std::cerr << "usage: scn-devs-sparse [--steps S] [--json] [n ...]\n";
      return 2;
    }
  }
  if (sizes.empty()) sizes = {100, 1000, 10000, 100000, 1000000};

  nlohmann::json rows = nlohmann::json::array();
  if (!json) std::printf("%10s %12s %12s %12s %14s %14s\n", "models", "steps", "transitions", "build s", "ns/transition", "ns/log2(n)");
  for (int n : sizes) {
    auto t0 = Clock::now();
    auto root = std::make_unique<Coupled>("ring");
    std::vector<Node*> nodes;
    nodes.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      std::string name = "n";
      name += std::to_string(i);
      nodes.push_back(&root->emplace<Node>(std::move(name), 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(i + 1)));
    }
    for (int i = 0; i < n; ++i) root->couple(nodes[i]->out, nodes[(i + 1) % n]->in);
    Simulator sim(std::move(root));
    auto t1 = Clock::now();
    sim.run(steps);
    auto t2 = Clock::now();
    const auto& st = sim.statistics();
    const double secs = std::chrono::duration<double>(t2 - t1).count();
    const double ns = 1e9 * secs / static_cast<double>(st.transitions.total());
    const double per_log = ns / std::log2(static_cast<double>(n));
    if (json) {
      rows.push_back({{"models", n}, {"steps", st.steps}, {"transitions", st.transitions.total()},
                      {"build_seconds", std::chrono::duration<double>(t1 - t0).count()},
                      {"simulation_seconds", secs}, {"ns_per_transition", ns}, {"ns_per_log2n", per_log}});
    } else {
      std::printf("%10d %12llu %12llu %12.3f %14.1f %14.2f\n", n, static_cast<unsigned long long>(st.steps),
                  static_cast<unsigned long long>(st.transitions.total()),
                  std::chrono::duration<double>(t1 - t0).count(), ns, per_log);
    }
  }
  if (json) std::cout << rows.dump() << "\n";
  return 0;
}
