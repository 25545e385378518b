#pragma once
// Paths every test needs: the source tree, a scratch folder of its own, a file's bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace scn::test {

namespace fs = std::filesystem;

/// The source tree (ctest sets SCN_SOURCE_DIR).
inline std::string source_dir() {
  const char* d = std::getenv("SCN_SOURCE_DIR");
  return d ? d : ".";
}

/// A fresh folder of this process and this test: ctest runs two jobs at once, so no test
/// shares a fixed /tmp name.
inline fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "none";
  const fs::path p = fs::temp_directory_path() / ("scn_" + name + "_" + std::to_string(::getpid()) + "_" + test);
  std::error_code ec;
  fs::remove_all(p, ec);
  fs::create_directories(p);
  return p;
}

/// A file's bytes ("" when it cannot be read).
inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace scn::test
