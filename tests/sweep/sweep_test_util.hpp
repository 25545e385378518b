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

// The block on one wire of tests/sweep/hoist.scn, hoisted 1 m at `hoist_rate`; `step` sets
// the run's cost.
inline std::string hoist_scenario(const std::string& step = "10 ms") {
  std::string text = read(SCN_SWEEP_HOIST_SCN);
  const std::string::size_type at = text.find("step = 10 ms");
  if (at != std::string::npos) text.replace(at + 7, 5, step);
  return text;
}

}  // namespace scn::sweep::test
