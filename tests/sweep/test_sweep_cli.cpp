// scn sweep end to end: per-case bytes equal single `scn run --set` runs; MPI ranks give the
// aggregate of local processes; a killed sweep resumes without touching finished cases; a
// changed definition is refused; a failing case is recorded and does not stop the sweep.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "sweep_test_util.hpp"

#ifdef SCN_CLI_PATH
namespace scn::sweep {
namespace {

namespace fs = std::filesystem;
using test::read;
using test::unique_dir;
using test::write;

struct Result {
  int code;
  std::string out;
};

Result scn(const std::string& dir, const std::string& args) {
  const std::string log = dir + "/cli_out.txt";
  const std::string cmd = std::string(SCN_CLI_PATH) + " " + args + " > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(log)};
}

const char* kGrid = "--grid mass=40:60:3t --list 'hoist_rate=1 m/min,2 m/min,3 m/min'";

TEST(SweepCli, GridCasesHaveTheBytesOfSingleRuns) {
  const std::string dir = unique_dir();
  write(dir + "/hoist.scn", test::hoist_scenario());
  const Result r = scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q -j 2 " + kGrid);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("9 cases: 9 passed"), std::string::npos) << r.out;
  int k = 0;
  for (const char* mass : {"40 t", "50 t", "60 t"})
    for (const char* rate : {"1 m/min", "2 m/min", "3 m/min"}) {
      char id[16];
      std::snprintf(id, sizeof id, "%04d", ++k);
      const std::string single = dir + "/single/" + id;
      const Result s = scn(dir, "run " + dir + "/hoist.scn -q -o " + single + " --set 'mass=" + mass +
                                    "' --set 'hoist_rate=" + rate + "'");
      ASSERT_EQ(s.code, 0) << s.out;
      for (const char* f : {"summary.json", "timeseries.csv", "events.jsonl"}) {
        const std::string a = read(dir + "/sw/cases/" + id + "/" + f), b = read(single + "/" + f);
        EXPECT_FALSE(a.empty()) << id << " " << f;
        EXPECT_EQ(a, b) << "case " << id << " " << f;
      }
    }
  // The aggregate lists each case with its parameters and the wire's maximum tension.
  const auto j = nlohmann::json::parse(read(dir + "/sw/sweep.json"));
  ASSERT_EQ(j["cases"].size(), 9u);
  EXPECT_EQ(j["cases"][4]["params"]["mass"], "50 t");
  EXPECT_EQ(j["cases"][4]["params"]["hoist_rate"], "2 m/min");
  const auto single5 = nlohmann::json::parse(read(dir + "/single/0005/summary.json"));
  EXPECT_EQ(j["cases"][4]["max_tension"]["W1"], single5["wires"][0]["max_tension"]);
  EXPECT_EQ(j["cases"][4]["status"], "ok");
  EXPECT_EQ(j["values"]["mass"].size(), 3u);
  EXPECT_NE(read(dir + "/sw/sweep.csv").find("0005,50 t,50000,2 m/min,"), std::string::npos);
  // `scn report` on the folder: the operability page over the two parameters.
  const Result rep = scn(dir, "report " + dir + "/sw --rows hoist_rate --cols mass");
  ASSERT_EQ(rep.code, 0) << rep.out;
  const std::string page = read(dir + "/sw/report.html");
  EXPECT_NE(page.find("Operability: hoist_rate × mass"), std::string::npos);
  EXPECT_NE(page.find("<tr><th>2 m/min</th>"), std::string::npos);
  EXPECT_NE(page.find("title=\"cases 0005\">pass"), std::string::npos);
}

TEST(SweepCli, MpiRanksGiveTheAggregateOfLocalProcesses) {
#ifndef SCN_MPIRUN
  GTEST_SKIP() << "built without MPI";
#else
  const std::string dir = unique_dir();
  write(dir + "/hoist.scn", test::hoist_scenario());
  const Result local = scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/local -q -j 2 " + kGrid);
  ASSERT_EQ(local.code, 0) << local.out;
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 " +
                          std::string(SCN_MPIRUN) + " -np 2 --oversubscribe " + SCN_CLI_PATH + " sweep " + dir +
                          "/hoist.scn -o " + dir + "/mpi -q " + kGrid + " > " + dir + "/mpi_out.txt 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read(dir + "/mpi_out.txt");
  // Rank 0 alone prints the summary.
  const std::string out = read(dir + "/mpi_out.txt");
  EXPECT_EQ(out.find("9 cases"), out.rfind("9 cases")) << out;
  for (const char* f : {"sweep.csv", "sweep.json", "sweep.def.json"}) EXPECT_EQ(read(dir + "/mpi/" + f), read(dir + "/local/" + f)) << f;
  for (const char* id : {"0001", "0002", "0009"})
    EXPECT_EQ(read(dir + "/mpi/cases/" + id + "/summary.json"), read(dir + "/local/cases/" + id + "/summary.json"));
#endif
}

// path → (bytes, mtime in ns) of every file under a folder.
std::map<std::string, std::pair<std::string, long long>> snapshot(const fs::path& dir) {
  std::map<std::string, std::pair<std::string, long long>> s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    struct stat st {};
    ::stat(e.path().c_str(), &st);
    s[e.path().string()] = {read(e.path().string()), st.st_mtim.tv_sec * 1'000'000'000LL + st.st_mtim.tv_nsec};
  }
  return s;
}

TEST(SweepCli, KilledSweepResumesWithoutTouchingFinishedCases) {
  const std::string dir = unique_dir();
  write(dir + "/hoist.scn", test::hoist_scenario("1 ms"));  // about 0.1 s to 0.5 s a case
  const std::vector<std::string> args = {SCN_CLI_PATH, "sweep", dir + "/hoist.scn", "-o", dir + "/sw", "-q", "-j", "1",
                                         "--list", "mass=40 t,45 t,50 t,55 t,60 t,65 t"};
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);  // its own process group: the sweep and its cases
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  // Kill the whole group as soon as the first completion markers are there.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool seen = false;
  while (!seen && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    seen = fs::exists(dir + "/sw/cases/0002/case.json");
  }
  ::kill(-pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(seen) << "no case finished within 120 s";

  std::vector<std::string> finished, unfinished;
  for (const auto& e : fs::directory_iterator(dir + "/sw/cases"))
    (fs::exists(e.path() / "case.json") ? finished : unfinished).push_back(e.path().filename().string());
  ASSERT_LT(finished.size(), 6u) << "all cases finished before the kill; the test needs slower cases";
  std::map<std::string, std::pair<std::string, long long>> before;
  for (const auto& id : finished) before.merge(snapshot(dir + "/sw/cases/" + id));
  const auto def_before = read(dir + "/sw/sweep.def.json");

  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a rewrite would show in the mtimes
  std::string again;
  for (std::size_t i = 1; i < args.size(); ++i) again += "'" + args[i] + "' ";
  const Result r = scn(dir, again);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("6 cases: 6 passed"), std::string::npos) << r.out;
  std::map<std::string, std::pair<std::string, long long>> after;
  for (const auto& id : finished) after.merge(snapshot(dir + "/sw/cases/" + id));
  EXPECT_EQ(before.size(), after.size());
  for (const auto& [path, v] : before) {
    ASSERT_TRUE(after.count(path)) << path;
    EXPECT_EQ(after[path].first, v.first) << path;
    EXPECT_EQ(after[path].second, v.second) << "rewritten: " << path;
  }
  EXPECT_EQ(read(dir + "/sw/sweep.def.json"), def_before);
  for (int k = 1; k <= 6; ++k) {
    char id[16];
    std::snprintf(id, sizeof id, "%04d", k);
    EXPECT_TRUE(fs::exists(dir + "/sw/cases/" + id + "/case.json")) << id;
  }
  // The rebuilt aggregate equals that of a sweep never interrupted.
  std::string fresh = again;
  fresh.replace(fresh.find(dir + "/sw"), (dir + "/sw").size(), dir + "/fresh");
  ASSERT_EQ(scn(dir, fresh).code, 0);
  EXPECT_EQ(read(dir + "/sw/sweep.csv"), read(dir + "/fresh/sweep.csv"));
  EXPECT_EQ(read(dir + "/sw/sweep.json"), read(dir + "/fresh/sweep.json"));
}

TEST(SweepCli, ChangedDefinitionInTheSameFolderIsRefused) {
  const std::string dir = unique_dir();
  write(dir + "/hoist.scn", test::hoist_scenario());
  ASSERT_EQ(scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q --grid mass=40:60:2t").code, 0);
  const Result same = scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q --grid mass=40:60:2t");
  EXPECT_EQ(same.code, 0) << same.out;
  const Result changed = scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q --grid mass=40:70:2t");
  EXPECT_EQ(changed.code, 1);
  EXPECT_NE(changed.out.find("holds another sweep"), std::string::npos) << changed.out;
  const Result other_until = scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q --grid mass=40:60:2t --until 5");
  EXPECT_EQ(other_until.code, 1) << other_until.out;
}

TEST(SweepCli, BadValuesNameTheParamAndDimension) {
  const std::string dir = unique_dir();
  write(dir + "/hoist.scn", test::hoist_scenario());
  const Result r = scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw --list 'mass=40 t,3 m'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--list mass=40 t,3 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mass needs mass (kg)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/sw/cases/0001")) << "nothing runs on bad input";
}

TEST(SweepCli, FailingCaseIsRecordedAndTheSweepGoesOn) {
  const std::string dir = unique_dir();
  // The statics off: the case must fail in the dynamics (it diverges), not before them.
  std::string text = test::hoist_scenario();
  text.replace(text.find("init {"), 6, "init {\n  statics = off");
  write(dir + "/hoist.scn", text);
  // 0.001 kg on a 500 MN wire: far too stiff for a 10 ms step, the run diverges.
  const Result r = scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q -j 1 --list 'mass=0.001 kg,50 t'");
  EXPECT_EQ(r.code, 1) << r.out;
  const auto j = nlohmann::json::parse(read(dir + "/sw/sweep.json"));
  EXPECT_EQ(j["cases"][0]["status"], "failed");
  EXPECT_NE(j["cases"][0]["reason"].get<std::string>().find("diverged"), std::string::npos) << j["cases"][0].dump();
  EXPECT_EQ(j["cases"][0]["passed"], false);
  EXPECT_EQ(j["cases"][1]["status"], "ok");
  EXPECT_EQ(j["counts"]["failed"], 1);
  EXPECT_EQ(j["counts"]["passed"], 1);
  // A failed case is complete: running again does not repeat it.
  const auto marker = read(dir + "/sw/cases/0001/case.json");
  EXPECT_EQ(scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q -j 1 --list 'mass=0.001 kg,50 t'").code, 1);
  EXPECT_EQ(read(dir + "/sw/cases/0001/case.json"), marker);
}

#ifdef SCN_TEST_ABORT_PLUGIN_DIR
TEST(SweepCli, CrashedCaseIsRecordedWithItsSignalAndTheSweepGoesOn) {
  const std::string dir = unique_dir();
  // A plug-in force module that aborts its process once t reaches `crash_at`.
  std::string text = "param crash_at = 1000 s\n" + test::hoist_scenario();
  text.replace(text.find("force gravity G { }"), 19, "force gravity G { }\nforce abort_at X { time = crash_at }");
  write(dir + "/hoist.scn", text);
  const std::string cmd = "sweep " + dir + "/hoist.scn -o " + dir + "/sw -q -j 2 --plugin-path " +
                          SCN_TEST_ABORT_PLUGIN_DIR + " --list 'crash_at=0.5 s,1000 s'";
  const Result r = scn(dir, cmd);
  EXPECT_EQ(r.code, 1) << r.out;
  const auto j = nlohmann::json::parse(read(dir + "/sw/sweep.json"));
  ASSERT_EQ(j["cases"].size(), 2u) << j.dump(2);
  EXPECT_EQ(j["cases"][0]["status"], "crashed") << j["cases"][0].dump();
  EXPECT_NE(j["cases"][0]["reason"].get<std::string>().find("SIGABRT"), std::string::npos) << j["cases"][0].dump();
  EXPECT_EQ(j["cases"][0]["passed"], false);
  EXPECT_EQ(j["cases"][1]["status"], "ok") << j["cases"][1].dump();
  const auto marker = nlohmann::json::parse(read(dir + "/sw/cases/0001/case.json"));
  EXPECT_EQ(marker["exit_status"], -SIGABRT);
  // A crashed case is complete: the same command again runs nothing and rewrites nothing.
  const std::string before = read(dir + "/sw/cases/0001/case.json");
  EXPECT_EQ(scn(dir, cmd).code, 1);
  EXPECT_EQ(read(dir + "/sw/cases/0001/case.json"), before);
}
#endif

TEST(SweepCli, MonteCarloWithASeedIsReproducible) {
  const std::string dir = unique_dir();
  write(dir + "/hoist.scn", test::hoist_scenario());
  const std::string mc = " -q --mc 'mass=normal(50 t, 2 t)' --samples 4 --until 2 ";
  ASSERT_EQ(scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/a --seed 7" + mc).code, 0);
  ASSERT_EQ(scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/b --seed 7" + mc).code, 0);
  ASSERT_EQ(scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/c --seed 8" + mc).code, 0);
  EXPECT_EQ(read(dir + "/a/sweep.csv"), read(dir + "/b/sweep.csv"));
  EXPECT_NE(read(dir + "/a/sweep.csv"), read(dir + "/c/sweep.csv"));
  // The same draws written as a sweep file.
  write(dir + "/mc.sweep", "mc mass = normal(50 t, 2 t)\nsamples 4\nseed 7\n");
  ASSERT_EQ(scn(dir, "sweep " + dir + "/hoist.scn -o " + dir + "/d -q --until 2 --sweep " + dir + "/mc.sweep").code, 0);
  EXPECT_EQ(read(dir + "/a/sweep.csv"), read(dir + "/d/sweep.csv"));
}

}  // namespace
}  // namespace scn::sweep
#endif
