#pragma once
// Shared by the sweep tests: a unique folder per test (ctest runs tests in parallel) and a
// small one-wire scenario whose mass and hoist rate are params.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace scn::sweep::test {

inline std::string unique_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) /
                                  ("scn_sweep_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                                   std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

inline void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A block of `mass` on one wire under a fixed point, hoisted 1 m at `hoist_rate`; `step`
// sets the run's cost.
inline std::string hoist_scenario(const std::string& step = "10 ms") {
  return R"(param mass = 50 t
param hoist_rate = 2 m/min

gravity = [0, 0, -9.81] m/s^2
integrator rk4 { step = )" + step + R"( }

body Top {
  fixed = true
  point tip = [0, 0, 20] m
}
body Block {
  mass = mass
  shape = box(4 m, 4 m, 2 m)
  point hook = [0, 0, 1] m
}
wire W1 {
  from = Top.tip
  to = Block.hook
  length = 10 m
  EA = 500 MN
  damping = 20 kN.s/m
  type = wire
  parts = 1
}
force gravity G { }
init {
  W1.length = 10 m
  Block.position = [0, 0, 9] m
}
action H "Hoist up" {
  start at 0 s
  do wire W1 rate = -hoist_rate
  until W1.length reaches 9 m
}
stop when all done
)";
}

}  // namespace scn::sweep::test
