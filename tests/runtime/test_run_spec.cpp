// The run spec and the defects found when it was cut out of the runtime: each scenario is
// written inline, run with the shipped plug-ins, and checked against a hand computation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <random>
#include <sstream>

#include "scn/dsl/plan.hpp"
#include "scn/plugin/observables.hpp"
#include "scn_test/results.hpp"
#include "scn_test/shipped.hpp"

using namespace scn;
using test::Series;
using test::Shipped;
using test::source_dir;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.80665;

/// Loads scenario text (written to a file of its own, as a user would) and checks it lints.
dsl::LoadResult load_text(const Shipped& s, const std::string& name, const std::string& text, std::string* errors = nullptr) {
  dsl::LoadResult r = s.text(test::scratch("runspec_src_" + name), name, text);
  const std::string all = test::diagnostics(r);
  if (errors != nullptr) *errors = all;
  else EXPECT_EQ(r.diagnostics.error_count(), 0u) << all;
  return r;
}

struct RunOut {
  runtime::RunResult result;
  fs::path out;
};

RunOut run_text(const std::string& name, const std::string& text, double record = 0.1, double until = devs::kInfinity) {
  Shipped s;
  const dsl::LoadResult r = load_text(s, name, text);
  runtime::Simulation sim = s.simulation(r);
  runtime::RunOptions o;
  o.record_interval = record;
  o.until = until;
  RunOut out;
  out.out = test::scratch("runspec_" + name);
  o.output_dir = out.out.string();
  out.result = sim.run(o);
  EXPECT_TRUE(out.result.ok) << out.result.error;
  return out;
}

// A 2 m link of 100 kg (centre of mass at 1 m) on a revolute joint, held horizontal by the
// drive: the effort is the static moment m g d.
const char* kArm = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Base { fixed = true }
body Link { mass = 100 kg  shape = box(2 m, 0.1 m, 0.1 m)  com = [1, 0, 0] m }
joint J1 { kind = revolute  parent = Base  child = Link  axis = [0, -1, 0] }
force gravity G { }
action Hold { start at 0 s  do joint J1 rate = 0.001 deg/s, ki = 0  until J1.torque > 500 N.m }
action Keep { start after Hold  do joint J1 rate = 0.001 deg/s, ki = 0  until elapsed 2 s }
)";

}  // namespace

// Defect 1: J.torque read 0 during a run and was declared dimensionless.
TEST(RunSpec, JointTorqueIsTheDriveEffortInNewtonMetres) {
  const RunOut r = run_text("torque", kArm);
  const Series s(r.out / "timeseries.csv");
  const double moment = 100 * kG * 1.0;  // m g d, the arm horizontal
  EXPECT_NEAR(s.last("J1.torque"), moment, 1e-3 * moment);
  ASSERT_EQ(r.result.actions.size(), 2u);
  EXPECT_EQ(r.result.actions[0].outcome, scenario::ActionOutcome::kDone);  // the until fired
}

// Defect 2: contact_force passed lint and the run then had no such observable.
TEST(RunSpec, ContactForceCarriesTheWeight) {
  const RunOut r = run_text("contact", R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 0.5 ms }
body Block { mass = 1000 kg  shape = box(2 m, 2 m, 1 m) }
force gravity G { }
force contact C { target = Block  with = ground  stiffness = 1e7 N/m  damping = 2e5 N.s/m }
init { Block.position = [0, 0, 0.5] m }
action Settle { start at 0 s  do normal  until elapsed 2 s }
action Watch { start at 0 s  do normal  until Block.contact_force > 9 kN }
)");
  const Series s(r.out / "timeseries.csv");
  // The four corners of the bottom face share the weight: it rests 1000 g / (4 k) down.
  EXPECT_NEAR(s.last("Block.z"), 0.5 - 1000 * kG / 4e7, 1e-6);
}

TEST(RunSpec, ModuleObservableWithoutTheModuleIsALintError) {
  Shipped s;
  std::string errors;
  const dsl::LoadResult r = load_text(s, "nomodule", R"(
integrator rk4 { step = 1 ms }
body Block { mass = 1 kg  shape = box(1 m, 1 m, 1 m) }
action A { start at 0 s  do normal  until Block.contact_force > 1 N }
)", &errors);
  EXPECT_GT(r.diagnostics.error_count(), 0u);
  EXPECT_NE(errors.find("no such module acts on 'Block'"), std::string::npos) << errors;
}

// Defect 3: shape sizes reach the multibody model, so the contact corners are the box's.
// Defect 4: `with = <fixed body>` uses the support's pose and its box's top face.
TEST(RunSpec, BoxRestsOnTheTopOfAFixedSupport) {
  const RunOut r = run_text("support", R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 0.5 ms }
body Support { fixed = true  shape = box(4 m, 4 m, 2 m) }
body Block { mass = 1000 kg  shape = box(2 m, 2 m, 1 m) }
force gravity G { }
force contact C { target = Block  with = Support  stiffness = 1e7 N/m  damping = 2e5 N.s/m }
init {
  Support.position = [0, 0, 4] m
  Block.position = [0, 0, 5.6] m
}
action Settle { start at 0 s  do normal  until elapsed 2 s }
)");
  // The support's top is at 4 + 1 = 5 m; the block's centre rests half its height above it.
  const Series s(r.out / "timeseries.csv");
  EXPECT_NEAR(s.last("Block.z"), 5.5 - 1000 * kG / 4e7, 1e-6);
}

TEST(RunSpec, ContactPointCanBeWritten) {
  const RunOut r = run_text("contact_at", R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 0.5 ms }
body Ball { mass = 10 kg  shape = sphere(0.5 m)  point bottom = [0, 0, -0.5] m }
force gravity G { }
force contact C { target = Ball  with = ground  contact_point = Ball.bottom  stiffness = 1e6 N/m  damping = 1e4 N.s/m }
init { Ball.position = [0, 0, 0.6] m }
action Settle { start at 0 s  do normal  until elapsed 2 s }
)");
  const Series s(r.out / "timeseries.csv");
  EXPECT_NEAR(s.last("Ball.z"), 0.5 - 10 * kG / 1e6, 1e-6);
}

// Defect 5: the recording rate no longer changes the trajectory, and the last row lands at
// the end time.
TEST(RunSpec, RecordingRateDoesNotChangeTheTrajectory) {
  const std::string text = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Base { fixed = true }
body Link { mass = 1 kg  shape = box(1 m, 0.05 m, 0.05 m)  com = [0.5, 0, 0] m }
joint J1 { kind = revolute  parent = Base  child = Link  axis = [0, -1, 0] }
force gravity G { }
init { J1.angle = 80 deg }
action Swing { start at 0 s  do normal  until elapsed 2.0004 s }
)";
  const RunOut coarse = run_text("rec_coarse", text, 0.1);
  const RunOut fine = run_text("rec_fine", text, 0.0005);
  const Series a(coarse.out / "timeseries.csv"), b(fine.out / "timeseries.csv");
  EXPECT_EQ(coarse.result.integrator_steps, fine.result.integrator_steps);
  // Row k of the coarse series is row 200 k of the fine one: the same state to round-off.
  const std::size_t ca = a.col("J1.angle"), cb = b.col("J1.angle");
  for (std::size_t k = 0; k + 1 < a.rows.size(); ++k) {
    ASSERT_LT(200 * k, b.rows.size());
    EXPECT_NEAR(a.rows[k][0], b.rows[200 * k][0], 1e-12);
    EXPECT_NEAR(a.rows[k][ca], b.rows[200 * k][cb], 1e-8) << "t = " << a.rows[k][0];
  }
  EXPECT_NEAR(a.rows.back()[0], 2.0004, 1e-9);  // the end time, not a step after it
  EXPECT_NEAR(b.rows.back()[0], 2.0004, 1e-9);
}

// Results a user reads: observable names with units, events that matter, wire extrema.
TEST(RunSpec, ResultsNameObservablesAndLogTransitions) {
  const RunOut r = run_text("results", kArm);
  std::ifstream side(r.out / "timeseries.json");
  const nlohmann::json cols = nlohmann::json::parse(side)["columns"];
  bool torque = false;
  for (const auto& c : cols)
    if (c["name"] == "J1.torque") torque = c["unit"] == "N.m";
  EXPECT_TRUE(torque);
  std::ifstream ev(r.out / "events.jsonl");
  std::string line;
  int starts = 0, polls = 0;
  while (std::getline(ev, line)) {
    const auto j = nlohmann::json::parse(line);
    starts += j["event"] == "start";
    polls += j["event"] == "poll";
  }
  EXPECT_EQ(starts, 2);
  EXPECT_EQ(polls, 0);
}

TEST(RunSpec, StaleResultsOfAnEarlierRunAreRemoved) {
  const fs::path dir = test::scratch("runspec_stale");
  fs::create_directories(dir);
  std::ofstream(dir / "timeseries.h5") << "old";
  const RunOut r = run_text("stale", kArm);
  (void)r;
  EXPECT_FALSE(fs::exists(dir / "timeseries.h5"));
  EXPECT_FALSE(fs::exists(dir / "timeseries.csv.partial"));
}

// After compile nothing of the language is read: no runtime source but compile.cpp names dsl::.
TEST(RunSpec, NoLanguageTypeAfterCompile) {
  for (const auto& e : fs::directory_iterator(source_dir() + "/runtime/src")) {
    if (e.path().filename() == "compile.cpp") continue;
    std::ifstream f(e.path());
    std::stringstream s;
    s << f.rdbuf();
    const std::string text = s.str();
    EXPECT_EQ(text.find("dsl::"), std::string::npos) << e.path();
    EXPECT_LE(std::count(text.begin(), text.end(), '\n'), 400) << e.path() << " is over 400 lines";
  }
}

// Every intrinsic observable (scn/plugin/observables.hpp) through lint and run: a scenario that
// ends on it, written with the unit of its declared dimension, and the value it ends at
// against a hand computation.
namespace {

const char* kRig = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Base { fixed = true  point top = [0, 0, 10] m }
body Arm { mass = 100 kg  shape = box(2 m, 0.1 m, 0.1 m)  com = [1, 0, 0] m }
joint J { kind = revolute  parent = Base  child = Arm  axis = [0, -1, 0]  origin = [0, 0, 20] m  max_torque = 2 kN.m }
body Spin { mass = 10 kg  shape = box(1 m, 0.1 m, 0.1 m)  com = [0.5, 0, 0] m }
joint K { kind = revolute  parent = Base  child = Spin  axis = [0, 0, 1]  origin = [5, 0, 20] m  damping = 100 N.m.s/rad }
body Lift { mass = 500 kg  shape = box(1 m, 1 m, 1 m) }
joint P { kind = prismatic  parent = Base  child = Lift  axis = [0, 0, 1]  origin = [-5, 0, 20] m }
body Block { mass = 2000 kg  shape = box(2 m, 2 m, 1 m)  point hook = [0, 0, 0.5] m }
wire W { from = Base.top  to = Block.hook  length = 5 m  EA = 100 MN  parts = 2  max_line_pull = 20 kN }
force gravity G { }
init { Block.position = [0, 0, 4.49950967] m }
action HoldJ { start at 0 s  do joint J rate = 0 deg/s, ki = 0  until elapsed 0.5 s }
action HoldP { start at 0 s  do joint P rate = 0 m/s, ki = 0  until elapsed 0.5 s }
action SpinK { start at 0 s  do joint K rate = 3 deg/s  until elapsed 5 s }
action Watch { start after HoldJ & HoldP  interval 3 s  do normal  until WATCH }
)";

struct Expected {
  const char* observable;
  double value;
  const char* unit;  // as the language writes it
  double tolerance;  // absolute, in that unit
  const char* column_unit;
};

}  // namespace

TEST(RunSpec, EveryIntrinsicObservableReadsThePhysicalValue) {
  const double g = kG, W = 2000 * g, stretch = W * 5.0 / (2 * 100e6);
  const double spin = 3.0 * M_PI / 180;
  const Expected table[] = {
      {"J.angle", 0.0, "deg", 0.01, "rad"},
      {"J.position", 0.0, "deg", 0.01, ""},
      {"J.rate", 0.0, "deg/s", 0.01, "rad/s"},
      {"J.torque", 100 * g * 1.0, "N.m", 1.0, "N.m"},       // m g d of the arm held horizontal
      {"J.torque_utilisation", 100 * g / 2000, "", 1e-3, ""},  // of max_torque = 2 kN.m
      {"K.rate", 3.0, "deg/s", 0.03, "rad/s"},              // the commanded rate
      {"K.torque", 100 * spin, "N.m", 0.1, "N.m"},          // damping × rate at steady speed
      {"P.position", 0.0, "m", 1e-3, "m"},
      {"P.rate", 0.0, "m/s", 1e-3, "m/s"},
      {"P.force", 500 * g, "N", 5.0, "N"},                  // the lift's weight
      {"W.length", 5.0, "m", 1e-9, "m"},
      {"W.span", 5.0 + stretch, "m", 1e-6, "m"},
      {"W.elongation", stretch, "m", 1e-6, ""},
      {"W.tension", W, "N", 20.0, "N"},
      {"W.tension_per_part", W / 2, "N", 10.0, ""},
      {"W.rate", 0.0, "m/s", 1e-12, ""},
      {"W.line_speed", 0.0, "m/s", 1e-12, ""},
      {"W.line_pull", W / 2, "N", 10.0, ""},                  // 2 parts, ideal sheaves
      {"W.line_pull_utilisation", W / 2 / 20e3, "", 1e-3, ""},  // of max_line_pull = 20 kN
      {"W.slack", 0.0, "", 1e-9, "1"},
      {"Block.x", 0.0, "m", 1e-6, "m"},
      {"Block.y", 0.0, "m", 1e-6, "m"},
      {"Block.z", 4.49950967, "m", 1e-5, "m"},
      {"Block.roll", 0.0, "deg", 1e-4, "rad"},
      {"Block.pitch", 0.0, "deg", 1e-4, "rad"},
      {"Block.yaw", 0.0, "deg", 1e-4, "rad"},
      {"Block.speed", 0.0, "m/s", 1e-3, ""},
  };
  // The table covers every declaration: J, K, P are joints, W a wire, Block a body.
  for (const auto& o : plugin::intrinsic_observables()) {
    const std::string prefixes = o.target == plugin::TargetKind::joint ? "JKP" : o.target == plugin::TargetKind::wire ? "W" : "B";
    bool covered = false;
    for (const Expected& e : table) {
      const std::string name = e.observable;
      covered = covered || (prefixes.find(name[0]) != std::string::npos && name.substr(name.find('.') + 1) == o.spec.name);
    }
    EXPECT_TRUE(covered) << "no row for the " << plugin::to_string(o.target) << " observable '" << o.spec.name << "'";
  }
  for (const Expected& e : table) {
    SCOPED_TRACE(e.observable);
    std::ostringstream cond;
    cond.precision(12);
    cond << e.observable << " > " << e.value - e.tolerance << " " << e.unit << " and " << e.observable << " < "
         << e.value + e.tolerance << " " << e.unit;
    std::string text = kRig;
    text.replace(text.find("WATCH"), 5, cond.str());
    std::string name = e.observable;
    std::replace(name.begin(), name.end(), '.', '_');
    const RunOut r = run_text("obs_" + name, text);
    ASSERT_EQ(r.result.actions.size(), 4u);
    const runtime::ActionResult& watch = r.result.actions[3];
    EXPECT_EQ(watch.outcome, scenario::ActionOutcome::kDone);
    EXPECT_NEAR(watch.end, 3.5, 1e-9);  // the condition held when Watch started
    if (*e.column_unit != '\0') {
      std::ifstream side(r.out / "timeseries.json");
      const nlohmann::json sidecar = nlohmann::json::parse(side);
      bool found = false;
      for (const auto& c : sidecar["columns"])
        if (c["name"] == e.observable) found = c["unit"] == e.column_unit;
      EXPECT_TRUE(found) << "column and unit of " << e.observable;
    }
  }
}

// Every scenario in docs/ is one a test runs: the plug-in guide's tutorial is the shipped
// examples/plugins/winch.scn, which the install test runs to the end with its plug-in.
TEST(RunSpec, PluginGuideScenarioIsTheShippedExample) {
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  const std::string guide = slurp(source_dir() + "/docs/plugins.md");
  const auto start = guide.find("```scn\n");
  ASSERT_NE(start, std::string::npos);
  const auto end = guide.find("```", start + 7);
  EXPECT_EQ(guide.substr(start + 7, end - start - 7), slurp(source_dir() + "/examples/plugins/winch.scn"));
}

// "Can this action still start" is one rule (scenario/condition.hpp); the dry-run planner
// keeps its static fixpoint and agrees with it before the run, on the examples and on
// generated scenarios with chains, joins, alternatives and cycles of waits.
TEST(RunSpec, PlannerAndRuntimeAgreeOnWhatCanStart) {
  Shipped s;
  std::vector<std::pair<std::string, std::string>> cases;
  for (const char* e : {"double_pendulum.scn", "two_link_arm.scn"}) {
    std::ifstream f(source_dir() + "/examples/" + e);
    std::stringstream t;
    t << f.rdbuf();
    cases.emplace_back(e, t.str());
  }
  std::mt19937 rng(7);
  for (int c = 0; c < 40; ++c) {
    const int n = 3 + static_cast<int>(rng() % 6);
    std::ostringstream t;
    t << "integrator rk4 { step = 1 ms }\nbody B { mass = 1 kg  shape = box(1 m, 1 m, 1 m) }\n";
    for (int i = 0; i < n; ++i) {
      t << "action A" << i << " { start ";
      const unsigned k = rng() % 4;
      auto ref = [&] { return "A" + std::to_string(rng() % n); };
      if (k == 0) t << "at " << (rng() % 5) << " s";
      else if (k == 1) t << "after " << ref();
      else if (k == 2) t << "after " << ref() << " & " << ref();
      else t << "after " << ref() << " | " << ref();
      t << "  do normal  until elapsed 1 s }\n";
    }
    cases.emplace_back("generated " + std::to_string(c), t.str());
  }
  int compared = 0;
  for (const auto& [name, text] : cases) {
    SCOPED_TRACE(name);
    std::string errors;
    std::string file = name;
    std::replace(file.begin(), file.end(), ' ', '_');
    const dsl::LoadResult r = load_text(s, "plan_" + file, text, &errors);
    // Deadlocks are lint errors (L05), yet the document is whole: compare on it too.
    bool only_deadlocks = true;
    for (const auto& d : r.diagnostics.all())
      if (d.severity == dsl::Severity::error && d.code != "L05") only_deadlocks = false;
    if (!only_deadlocks) continue;
    const dsl::Plan plan = dsl::make_plan(r.doc, s.manifests);
    const runtime::RunSpec spec = runtime::compile(r.doc, &r.sources, s.manifests);
    scenario::ScenarioPlan sp;
    for (const auto& a : spec.actions) sp.actions.push_back({a.id, a.trigger, a.interval, a.poll});
    const std::vector<scenario::ActionOutcome> none(sp.actions.size(), scenario::ActionOutcome::kNotStarted);
    for (std::size_t i = 0; i < sp.actions.size(); ++i)
      EXPECT_EQ(plan.actions[i].can_start, scenario::can_still_start(sp, none, i)) << sp.actions[i].id;
    ++compared;
  }
  EXPECT_GT(compared, 25);
}

// A guard fires when its whole condition becomes true, not when one relation of it does: a
// body falls from z = 100 m past 90, 85 and 80 m, and never above 1000 m.
TEST(RunSpec, GuardFiresOnTheWholeConditionNotOnOneRelation) {
  const char* kFall = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body B { mass = 1 t  shape = box(1 m, 1 m, 1 m) }
force gravity G { }
init { statics = off  B.position = [0, 0, 100] m }
guard Never1 when B.z > 1000 m and (B.z < 90 m or B.z > 2000 m)
guard Never2 when B.z < 80 m and B.z < 85 m and B.z > 1000 m
guard Below90 when B.z < 90 m and (B.z > 50 m or B.z > 2000 m)
guard NotAbove85 when not (B.z > 85 m)
action Fall { start at 0 s  do normal  until elapsed 5 s }
)";
  const RunOut r = run_text("guard_whole", kFall);
  std::map<std::string, int> fires(r.result.guard_firings.begin(), r.result.guard_firings.end());
  EXPECT_EQ(fires["Never1"], 0);
  EXPECT_EQ(fires["Never2"], 0);
  EXPECT_EQ(fires["Below90"], 1);
  EXPECT_EQ(fires["NotAbove85"], 1);
  // Free fall: z = 100 − g t²/2 reaches 90 m at √(20/g) and 85 m at √(30/g).
  std::map<std::string, double> when;
  std::ifstream log(r.out / "events.jsonl");
  for (std::string line; std::getline(log, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j["event"] == "guard fired") when[j["who"].get<std::string>()] = j["t"].get<double>();
  }
  EXPECT_NEAR(when["Below90"], std::sqrt(20 / kG), 1e-6);
  EXPECT_NEAR(when["NotAbove85"], std::sqrt(30 / kG), 1e-6);
}
