#pragma once
// Reading a run's results in tests: its actions by id and timeseries.csv by column; and the
// switch that keeps whole runs of the shipped examples to the optimised build.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scn/runtime/simulation.hpp"

namespace scn::test {

/// An action's result by id; throws when the run has no such action.
inline const runtime::ActionResult& action(const runtime::RunResult& r, const std::string& id) {
  for (const auto& a : r.actions)
    if (a.id == id) return a;
  throw std::runtime_error("no action " + id);
}

/// timeseries.csv by column name.
struct Series {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  explicit Series(const std::filesystem::path& file) {
    std::ifstream f(file);
    std::string line, cell;
    std::getline(f, line);
    std::stringstream h(line);
    while (std::getline(h, cell, ',')) names.push_back(cell);
    while (std::getline(f, line)) {
      std::stringstream r(line);
      std::vector<double> row;
      while (std::getline(r, cell, ',')) row.push_back(std::atof(cell.c_str()));
      rows.push_back(row);
    }
  }
  /// The column's index; throws when there is none.
  std::size_t col(const std::string& n) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return i;
    throw std::runtime_error("no column " + n);
  }
  double last(const std::string& n) const { return rows.back()[col(n)]; }
};

/// True where whole runs of the shipped lifts and examples are left out: the asan test preset
/// sets SCN_TEST_NO_FULL_RUNS, as each such run takes a quarter of an hour under the
/// sanitizers. There every example's first 20 s run instead (`example_start.*`,
/// tests/cli/CMakeLists.txt); the whole runs are tested in the release build.
inline bool full_runs_off() {
  const char* v = std::getenv("SCN_TEST_NO_FULL_RUNS");
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

}  // namespace scn::test

/// First statement of a test that runs a shipped example to its end.
#define SCN_TEST_FULL_RUN()                                                                   \
  do {                                                                                        \
    if (::scn::test::full_runs_off()) GTEST_SKIP() << "whole example run: release build only"; \
  } while (0)
