// Hostile use of `scn`: options in any order, usage errors, input that is a pipe, a device
// or a folder, bytes that are not UTF-8, a results folder that cannot be written, signals
// during a run. Every case must end with a clear message and a documented exit code.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>

#include <algorithm>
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

// `command` (a program and its arguments) through bash, with its output captured.
CliRun run_command(const std::string& command, const std::string& stdin_redirect = "") {
  const fs::path dir = scratch();
  const std::string cmd = command + " > " + (dir / "out.txt").string() + " 2> " +
                          (dir / "err.txt").string() + stdin_redirect;
  const int status = std::system(("bash -c '" + cmd + "'").c_str());
  return {WEXITSTATUS(status), slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

CliRun run(const std::string& args, const std::string& stdin_redirect = "") {
  return run_command(std::string(SCN_CLI_PATH) + " " + args, stdin_redirect);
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

// SIGKILL cannot be handled: what was streamed before it stays readable as a marked partial
// run (the .partial names, no summary), nothing of another run sits beside it, and the next
// run into the folder says what it found and replaces it.
TEST(CliRobust, SigkillDuringTheRunKeepsAReadablePartialRun) {
  const fs::path out = scratch() / "results";
  const std::string f = src("examples/two_link_arm.scn");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(SCN_CLI_PATH, SCN_CLI_PATH, "run", "-q", f.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path partial = out / "timeseries.csv.partial";
  auto complete_lines = [&] {
    const std::string t = slurp(partial);
    return static_cast<int>(std::count(t.begin(), t.end(), '\n'));
  };
  for (int i = 0; i < 1200 && complete_lines() < 3 && !fs::exists(out / "summary.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) GTEST_SKIP() << "the run ended before it could be killed";
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  // Only result files, complete or in progress; no summary, no finished time series.
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string n = e.path().filename().string();
    const bool known = n.rfind("timeseries.", 0) == 0 || n.rfind("events.jsonl", 0) == 0 || n == "model.json";
    EXPECT_TRUE(known) << "stray file " << n;
  }
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));

  // Every complete row has the header's columns and a time that does not go back.
  std::istringstream rows(slurp(partial));
  std::string line;
  ASSERT_TRUE(std::getline(rows, line));
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  const auto columns = fields(line);
  EXPECT_GE(columns, 2);
  int n = 0;
  double last_t = -1;
  const std::string text = slurp(partial);
  const std::size_t complete_end = text.rfind('\n');
  std::istringstream body(text.substr(0, complete_end + 1));
  std::getline(body, line);  // header
  while (std::getline(body, line)) {
    EXPECT_EQ(fields(line), columns) << line;
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GE(t, last_t);
    last_t = t;
    ++n;
  }
  EXPECT_GE(n, 1);

  // The next run into the folder names what it found, then leaves one complete run.
  const CliRun next = run("run -q --until \"0.2 s\" " + f + " -o " + out.string());
  EXPECT_EQ(next.code, 0) << next.err;
  EXPECT_NE(next.err.find("holds the partial results of an earlier run that did not finish"), std::string::npos) << next.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(partial));
}

TEST(CliRobust, DeepNestingIsAnError) {
  const fs::path f = write("deep.scn", "param p = " + std::string(5000, '(') + "1 m" + std::string(5000, ')') + "\n");
  const CliRun r = run("lint --format json " + f.string());
  EXPECT_EQ(r.code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["files"][0]["diagnostics"][0]["column"], 112);  // first token inside level 101
}

// A value lint rejects stops `scn run` before t = 0 with the same file:line:col.
TEST(CliRobust, InvalidValueStopsRunAtItsPosition) {
  const fs::path f = write("big.scn", "param a = 1e400\n");
  const std::string where = f.string() + ":1:11: error: number out of range: larger than 1.8e308 [L18]";
  const CliRun lint = run("lint " + f.string());
  EXPECT_EQ(lint.code, 1);
  EXPECT_NE(lint.out.find(where), std::string::npos) << lint.out;
  const CliRun r = run("run -q " + f.string() + " -o " + (scratch() / "o").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing was run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch() / "o"));
}

// <prefix>/bin/scn reads <prefix>/share/scn/stdlib and nothing else (not the source tree it
// was built from).
TEST(CliRobust, InstalledScnReadsOnlyItsOwnStdlib) {
  const fs::path prefix = scratch() / "prefix";
  fs::create_directories(prefix / "bin");
  fs::copy_file(SCN_CLI_PATH, prefix / "bin" / "scn", fs::copy_options::overwrite_existing);
  const fs::path f = write("ft.scn", "import std.units\nparam a = 3 ft\n");
  const std::string lint = "env -u SCN_STDLIB " + (prefix / "bin" / "scn").string() + " lint " + f.string();
  const CliRun missing = run_command(lint);
  EXPECT_EQ(missing.code, 1) << missing.out << missing.err;
  EXPECT_NE(missing.out.find("cannot find import std.units"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("looked for " + (prefix / "share" / "scn" / "stdlib" / "units.scn").string()), std::string::npos)
      << missing.out;
  fs::create_directories(prefix / "share" / "scn");
  fs::copy(src("stdlib"), prefix / "share" / "scn" / "stdlib", fs::copy_options::recursive);
  const CliRun found = run_command(lint);
  EXPECT_EQ(found.code, 0) << found.out << found.err;
}

}  // namespace
#endif
