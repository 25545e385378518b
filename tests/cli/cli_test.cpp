// The `scn` executable: exit codes and machine-readable output.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_util.hpp"

#ifdef SCN_CLI_PATH
namespace {

struct CliRun {
  int code;
  std::string out;
};

CliRun run(const std::string& args) {
  // One file per test: ctest runs the tests of this file in parallel.
  const std::string out_file = ::testing::TempDir() + "/scn_cli_out_" +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
  const std::string cmd = std::string(SCN_CLI_PATH) + " " + args + " > " + out_file + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out_file);
  std::ostringstream ss;
  ss << in.rdbuf();
  return {WEXITSTATUS(status), ss.str()};
}

std::string src(const std::string& rel) { return scn::dsl::test::source_dir() + "/" + rel; }

TEST(Cli, LintExitCodes) {
  EXPECT_EQ(run("lint " + src("examples/two_link_arm.scn") + " " + src("examples/double_pendulum.scn")).code, 0);
  EXPECT_EQ(run("lint " + src("tests/dsl/lint/deadlock.scn")).code, 1);
  EXPECT_EQ(run("lint " + src("tests/dsl/lint/no_stop.scn")).code, 0);             // warnings only
  EXPECT_EQ(run("lint --werror " + src("tests/dsl/lint/no_stop.scn")).code, 1);
  EXPECT_EQ(run("lint " + src("tests/dsl/lint/does_not_exist.scn")).code, 2);
}

TEST(Cli, LintJson) {
  const CliRun r = run("lint --format json " + src("tests/dsl/lint/overlap.scn") + " " + src("examples/two_link_arm.scn"));
  EXPECT_EQ(r.code, 1);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 2u);
  EXPECT_EQ(j["files"][0]["diagnostics"][0]["code"], "L09");
  EXPECT_EQ(j["files"][0]["diagnostics"][0]["line"], 9);
  EXPECT_EQ(j["files"][1]["diagnostics"].size(), 0u);
  EXPECT_EQ(j["errors"], 1);
}

TEST(Cli, LintSet) {
  // A6 with the verbatim pay-in rate through a parameter override is unreachable.
  const CliRun r = run("lint --set \"hoist_rate=-0.1 m/min\" " + src("examples/two_link_arm.scn"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("[L06]"), std::string::npos) << r.out;
}

TEST(Cli, PlanTextJsonDot) {
  const CliRun t = run("plan " + src("examples/double_pendulum.scn"));
  EXPECT_EQ(t.code, 0);
  EXPECT_NE(t.out.find("critical path: Actor1 -> Actor3"), std::string::npos) << t.out;
  const std::string dot = ::testing::TempDir() + "/scn_plan_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".dot";
  const CliRun j = run("plan --json --dot " + dot + " " + src("examples/two_link_arm.scn"));
  EXPECT_EQ(j.code, 0);
  const auto json = nlohmann::json::parse(j.out);
  EXPECT_EQ(json["actions"].size(), 6u);
  std::ifstream in(dot);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "digraph scenario {");
  EXPECT_EQ(run("plan " + src("tests/dsl/lint/deadlock.scn")).code, 1);
}

}  // namespace
#endif
