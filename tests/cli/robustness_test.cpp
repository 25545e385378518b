// Hostile use of `scn`: options in any order, usage errors, input that is a pipe, a device
// or a folder, bytes that are not UTF-8, a results folder that cannot be written, signals
// during a run. Every case must end with a clear message and a documented exit code.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "test_util.hpp"

#ifdef SCN_CLI_PATH
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code;
  std::string out, err;
};

// A folder of its own per test: ctest runs two jobs, never share a fixed /tmp name.
fs::path scratch() {
  const fs::path p = fs::path(::testing::TempDir()) /
                     ("scn_cli_robust_" + std::to_string(::getpid()) + "_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliRun run(const std::string& args, const std::string& stdin_redirect = "") {
  const fs::path dir = scratch();
  const std::string cmd = std::string(SCN_CLI_PATH) + " " + args + " > " + (dir / "out.txt").string() + " 2> " +
                          (dir / "err.txt").string() + stdin_redirect;
  const int status = std::system(("bash -c '" + cmd + "'").c_str());
  return {WEXITSTATUS(status), slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

std::string src(const std::string& rel) { return scn::dsl::test::source_dir() + "/" + rel; }

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

TEST(CliRobust, RepeatableOptionBeforeTheFile) {
  const std::string f = src("examples/double_pendulum.scn");
  EXPECT_EQ(run("lint --set \"speed=2 deg/s\" " + f).code, 0);
  EXPECT_EQ(run("lint --set \"speed=2 deg/s\" --set \"speed=3 deg/s\" " + f).code, 0);
  EXPECT_EQ(run("plan --plugin-path " + scratch().string() + " " + f).code, 0);
  EXPECT_EQ(run("lint " + f + " --set \"speed=2 deg/s\"").code, 0);
}

TEST(CliRobust, UsageErrorsExit2) {
  EXPECT_EQ(run("lint").code, 2);
  EXPECT_EQ(run("lint --no-such-option x.scn").code, 2);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("--help").code, 0);
}

TEST(CliRobust, Version) {
  const CliRun r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("scn ", 0), 0u) << r.out;
}

TEST(CliRobust, UntilUsesTheLanguagesNumbers) {
  const CliRun hex = run("run --until 0x10 -q " + src("examples/double_pendulum.scn") + " -o " + (scratch() / "o").string());
  EXPECT_EQ(hex.code, 2);
  EXPECT_NE(hex.err.find("--until '0x10'"), std::string::npos) << hex.err;
  const CliRun length = run("run --until \"10 m\" -q " + src("examples/double_pendulum.scn"));
  EXPECT_EQ(length.code, 2);
  EXPECT_NE(length.err.find("expected a time, got length (m)"), std::string::npos) << length.err;
  EXPECT_EQ(run("run --until \"-1 s\" -q " + src("examples/double_pendulum.scn")).code, 2);
}

TEST(CliRobust, ScenarioFromAPipe) {
  const std::string f = src("examples/double_pendulum.scn");
  EXPECT_EQ(run("lint /dev/stdin", " < " + f).code, 0);
  EXPECT_EQ(run("lint <(cat " + f + ")").code, 0);
  EXPECT_EQ(run("plan /dev/stdin", " < " + f).code, 0);
}

TEST(CliRobust, DeviceAndFolderAreErrors) {
  const CliRun zero = run("lint /dev/zero");
  EXPECT_EQ(zero.code, 2);
  EXPECT_NE(zero.err.find("'/dev/zero' is larger than 64 MiB"), std::string::npos) << zero.err;
  const CliRun folder = run("lint " + scratch().string());
  EXPECT_EQ(folder.code, 2);
  EXPECT_NE(folder.err.find("is a folder, not a scenario file"), std::string::npos) << folder.err;
  EXPECT_EQ(run("plan " + scratch().string()).code, 2);
  EXPECT_EQ(run("run -q " + scratch().string()).code, 2);
}

TEST(CliRobust, JsonOnBytesThatAreNotUtf8) {
  // A Latin-1 title, a Latin-1 byte in a name and in the file name.
  const std::string text = "action A1 \"L\xe9ger\" {\n  start at 0 s\n  do normal\n  until elapsed 1 s\n}\nparam \xe9 = 1 m\n";
  const fs::path f = write("caf\xe9.scn", text);
  const CliRun lint = run("lint --format json \"" + f.string() + "\"");
  EXPECT_EQ(lint.code, 1);
  const auto j = nlohmann::json::parse(lint.out);  // throws on invalid UTF-8
  EXPECT_EQ(j["files"][0]["diagnostics"][0]["code"], "L01");
  EXPECT_EQ(j["files"][0]["diagnostics"][0]["message"], "expected identifier, found '\xEF\xBF\xBD'");
  const fs::path ok = write("title.scn", "action A1 \"L\xe9ger\" {\n  start at 0 s\n  do normal\n  until elapsed 1 s\n}\n");
  const CliRun plan = run("plan --json \"" + ok.string() + "\"");
  EXPECT_EQ(plan.code, 0);
  EXPECT_EQ(nlohmann::json::parse(plan.out)["actions"][0]["title"], "L\xEF\xBF\xBDger");
  const CliRun set = run("lint --format json --set \"speed=\xe9\" " + src("examples/double_pendulum.scn"));
  EXPECT_EQ(set.code, 1);
  EXPECT_TRUE(nlohmann::json::accept(set.out)) << set.out;
}

TEST(CliRobust, SummaryWithALatin1Title) {
  std::string text = slurp(src("examples/double_pendulum.scn"));
  const std::string title = "Turn Joint 0 to 45 deg";
  text.replace(text.find(title), title.size(), "L\xe9ger");
  const fs::path f = write("run.scn", text);
  const fs::path out = scratch() / "results";
  EXPECT_EQ(run("run -q \"" + f.string() + "\" -o " + out.string()).code, 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["actions"][0]["title"], "L\xEF\xBF\xBDger");
}

TEST(CliRobust, UnwritableResultsFolderBeforeTheRun) {
  const fs::path file = write("in_the_way", "x");
  const CliRun r = run("run -q " + src("examples/double_pendulum.scn") + " -o " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exists and is not a folder; nothing was run"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // nothing simulated
  const CliRun dev = run("run -q " + src("examples/double_pendulum.scn") + " -o /dev/null/results");
  EXPECT_EQ(dev.code, 2);
  EXPECT_NE(dev.err.find("cannot create folder '/dev/null/results'"), std::string::npos) << dev.err;
}

// A long run stopped by a signal keeps its results and says which signal ended it.
void stop_with(int sig, const char* reason) {
  const fs::path out = scratch() / "results";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string f = src("examples/two_link_arm.scn");
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(SCN_CLI_PATH, SCN_CLI_PATH, "run", "-q", f.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the run has started (the probe created the folder), then signal it.
  for (int i = 0; i < 600 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["end_reason"], reason);
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
}

TEST(CliRobust, SigtermKeepsResults) { stop_with(SIGTERM, "interrupted (SIGTERM)"); }
TEST(CliRobust, SighupKeepsResults) { stop_with(SIGHUP, "interrupted (SIGHUP, terminal closed)"); }
TEST(CliRobust, SigintKeepsResults) { stop_with(SIGINT, "interrupted (Ctrl-C)"); }

TEST(CliRobust, DeepNestingIsAnError) {
  const fs::path f = write("deep.scn", "param p = " + std::string(5000, '(') + "1 m" + std::string(5000, ')') + "\n");
  const CliRun r = run("lint --format json " + f.string());
  EXPECT_EQ(r.code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["files"][0]["diagnostics"][0]["column"], 112);  // first token inside level 101
}

}  // namespace
#endif
