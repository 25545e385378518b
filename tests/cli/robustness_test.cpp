// Hostile use of `scn`: options in any order, usage errors, input that is a pipe, a device
// or a folder, bytes that are not UTF-8, a results folder that cannot be written, signals
// during a run. Every case must end with a clear message and a documented exit code.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

// A CSV column by name: the rows' values (time first).
std::vector<std::vector<double>> csv_rows(const fs::path& file, std::vector<std::string>& names) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::istringstream c(line); std::getline(c, line, ',');) row.push_back(std::atof(line.c_str()));
    rows.push_back(row);
  }
  return rows;
}

// A 1 t box dropped 0.2 m onto a stiff contact (four corners of 1e8 N/m: ω = √(4e8 / 1000) =
// 632 rad/s) with a semi-implicit Euler step of 3.5 ms: ωh = 2.2, beyond the method's
// stability limit ωh < 2, so every bounce gives energy back. Nothing drives it, so its mechanical
// energy may not grow: the run stops where it grows by more than m (g · 10 m + ½ (10 m/s)²)
// = 148 kJ, exits 1 as a failed run, and keeps and flags what it had until the last good step.
TEST(CliRobust, DivergingStiffContactStopsTheRun) {
  const fs::path f = write("bounce.scn", R"(
gravity = [0, 0, -9.80665] m/s^2
integrator semi_implicit_euler { step = 3.5 ms }
body Block { mass = 1000 kg  shape = box(2 m, 2 m, 1 m) }
force gravity G { }
force contact C { target = Block  with = ground  stiffness = 1e8 N/m }
init {
  statics = off
  Block.position = [0, 0, 0.7] m
}
action Settle { start at 0 s  do normal  until elapsed 60 s }
)");
  const fs::path out = scratch() / "o";
  const CliRun r = run("run -q " + f.string() + " -o " + out.string() + " --record 0.0035");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("the run diverged: the mechanical energy grew by"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reduce the step"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["end_reason"], "diverged");
  EXPECT_FALSE(j["ok"].get<bool>());
  ASSERT_TRUE(j.contains("diverged"));
  const double t_bad = j["diverged"]["time"], t_good = j["diverged"]["last_good"];
  EXPECT_LT(t_good, t_bad);
  EXPECT_NEAR(t_bad - t_good, 0.0035, 1e-9);  // one step
  EXPECT_LT(t_bad, 60.0);
  EXPECT_DOUBLE_EQ(j["end_time"].get<double>(), t_good);
  // The times in the message are the summary's.
  char bad[64], good[64];  // messages print 9 significant digits
  std::snprintf(bad, sizeof bad, "t = %.9g s: the run diverged", t_bad);
  std::snprintf(good, sizeof good, "kept up to t = %.9g s", t_good);
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err << " / " << bad;
  EXPECT_NE(r.err.find(good), std::string::npos) << r.err << " / " << good;
  // The kept series ends by the last good step, and nothing in it is beyond the bound: the
  // energy m (½ v_z² + g z) − E0 stays below the bound at every row.
  std::vector<std::string> names;
  const auto rows = csv_rows(out / "timeseries.csv", names);
  ASSERT_FALSE(rows.empty());
  // The last sample is the last one due (every 3.5 ms) at or before the last good step.
  EXPECT_LE(rows.back()[0], t_good + 1e-9);
  EXPECT_GT(rows.back()[0], t_good - 0.0035 - 1e-9);
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t z = col("Block.z");
  ASSERT_LT(z, names.size());
  double z_max = 0;
  for (const auto& row : rows) z_max = std::max(z_max, row[z]);
  const double g = 9.80665, bound = 1000 * (g * 10 + 50);
  EXPECT_LT(1000 * g * (z_max - 0.7), bound);  // at the top of a bounce v_z = 0
}

// Exit 3 from a drive at its capacity. A 10 t boom, its centre of mass 5 m out, luffed from
// the horizontal at 0.1 deg/s: at constant rate the drive's torque is the static moment
// m g d = 10 000 · 9.80665 · 5 = 490.3 kN.m, beyond max_torque = 100 kN.m at the drive's
// first evaluation, when the action starts (t = 0): the action fails, the drive holds, the run goes on to
// its end, `failed_actions` names it and `scn run` exits 3. A winch whose max_line_pull is
// below the weight it hangs (20 t: 196 kN against 150 kN) fails the same way.
TEST(CliRobust, DriveAtItsCapacityFailsTheActionAndExits3) {
  const fs::path f = write("capacity.scn", R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 10 ms }
multibody crane {
  body Base { fixed = true }
  body Boom { mass = 10 t  shape = box(10 m, 1 m, 1 m)  com = [5, 0, 0] m }
  joint Luff { kind = revolute  parent = Base  child = Boom  axis = [0, -1, 0]  max_torque = 100 kN.m }
}
body Gantry { fixed = true  point sheave = [0, 20, 30] m }
body Block { mass = 20 t  shape = box(2 m, 2 m, 2 m)  point lug = [0, 0, 1] m }
wire W { from = Gantry.sheave  to = Block.lug  length = 10 m  EA = 1000 MN  max_line_pull = 150 kN }
force gravity G { }
action Raise { start at 0 s  do joint Luff rate = 0.1 deg/s  until Luff.angle reaches 10 deg }
action Hoist { start at 0 s  do wire W rate = -1 m/min  until W.length reaches 5 m }
)");
  const fs::path out = scratch() / "o";
  const CliRun r = run("run -q " + f.string() + " -o " + out.string());
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  // The action table says so too (it had said `done`).
  EXPECT_NE(r.out.find("\n  Raise       failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  Hoist       failed"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("scn: action Raise failed: its drive exceeded max_torque at t = 0.000 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scn: action Hoist failed: its drive exceeded max_line_pull at t = 0.000 s"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_EQ(j["failed_actions"], nlohmann::json::array({"Raise", "Hoist"}));
  const double g = 9.80665;
  for (const auto& a : j["actions"]) {
    ASSERT_TRUE(a.contains("drive_reports")) << a.dump();
    const auto& d = a["drive_reports"][0];
    EXPECT_TRUE(d["failed"].get<bool>());
    EXPECT_EQ(a["outcome"], "failed");
    EXPECT_NEAR(d["time"].get<double>(), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(a["end"].get<double>(), 0.0);  // ended when it found it
    if (a["id"] == "Raise") {
      EXPECT_EQ(d["what"], "max_torque");
      EXPECT_DOUBLE_EQ(d["capacity"].get<double>(), 100e3);
      const double moment = 10e3 * g * 5 * std::cos(0.1 * 0.1 * M_PI / 180);
      EXPECT_NEAR(std::abs(d["value"].get<double>()), moment, 1e-6 * moment);
    } else {
      EXPECT_EQ(d["what"], "max_line_pull");
      EXPECT_DOUBLE_EQ(d["capacity"].get<double>(), 150e3);
      EXPECT_GT(d["value"].get<double>(), 150e3);
      EXPECT_NEAR(d["value"].get<double>(), 20e3 * g, 0.05 * 20e3 * g);  // the weight, plus the start's jerk
    }
  }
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
