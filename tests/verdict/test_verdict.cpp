// The lift-plan verdict: each check on a small scenario built to pass and one built to fail,
// with the worst value and its time against closed forms; the built-in warnings; the
// capacity settings in the language; the exit codes of `scn run`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "scn/plugin/capacities.hpp"
#include "scn_test/shipped.hpp"

using namespace scn;
namespace fs = std::filesystem;
using test::Shipped;

namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = M_PI / 180.0;

/// Loads the text (written to a scratch file of its own); the diagnostics as text.
dsl::LoadResult load(const Shipped& s, const std::string& name, const std::string& text, std::string& diags) {
  dsl::LoadResult r = s.text(test::scratch("verdict_src_" + name), name, text);
  diags += test::diagnostics(r);
  return r;
}

struct Outcome {
  fs::path dir;
  runtime::RunResult result;
  nlohmann::json summary;
  const runtime::VerdictCheck* check(const std::string& name, const std::string& subject = "") const {
    for (const auto& c : result.verdict.checks)
      if (c.name == name && (subject.empty() || c.subject == subject)) return &c;
    return nullptr;
  }
  bool warned(const std::string& kind, const std::string& subject) const {
    for (const auto& w : result.verdict.warnings)
      if (w.kind == kind && w.subject == subject) return true;
    return false;
  }
};

Outcome run(const std::string& name, const std::string& text, double record = 0.1) {
  Shipped s;
  std::string diags;
  const dsl::LoadResult r = load(s, name, text, diags);
  EXPECT_EQ(r.diagnostics.error_count(), 0u) << diags;
  runtime::Simulation sim = s.simulation(r);
  runtime::RunOptions o;
  o.record_interval = record;
  o.output_dir = test::scratch("verdict_" + name).string();
  Outcome out;
  out.dir = o.output_dir;
  out.result = sim.run(o);
  EXPECT_TRUE(out.result.ok) << out.result.error;
  std::ifstream f(fs::path(o.output_dir) / "summary.json");
  out.summary = nlohmann::json::parse(f);
  return out;
}

std::string replace_all(std::string s, const std::string& what, const std::string& by) {
  EXPECT_NE(s.find(what), std::string::npos) << what;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + by.size())) s.replace(at, what.size(), by);
  return s;
}

std::string replace(std::string s, const std::string& what, const std::string& by) {
  const auto at = s.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  if (at != std::string::npos) s.replace(at, what.size(), by);
  return s;
}

// ---------------------------------------------------------------------------------------
// Hook load, DAF: a 50 t block resting on stiff ground (each bottom corner 1e10 N/m, so it
// starts at its static sink W/(4k), the wire just taut) is lifted off by a wire hauled in at
// v = 0.1 m/s. Once the tension reaches the weight W the block leaves the ground at rest and
// the wire-load system rings: T = W + v √(k m) sin ω t, ω = √(k/m), k = EA/L, so the
// achieved DAF is 1 + v ω/g and the peak comes a quarter period π/(2ω) after lift-off
// (0.196 s + 0.070 s); the hoisting stops at 0.45 s, before the ringing's second crest.
const double kMass = 50e3, kEA = 500e6, kL = 20.0, kV = 0.1, kStep = 0.5e-3;
const char* kLiftOff = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 0.5 ms }
body Crane { fixed = true  point top = [0, 0, 22] m }
body Block { mass = 50 t  shape = box(4 m, 4 m, 2 m)  point hook = [0, 0, 1] m }
init { statics = off  Block.position = [0, 0, 0.999987742] m }
wire W1 { from = Crane.top  to = Block.hook  length = 20.0000123 m  EA = 500 MN  SWL = 80 tf }
force gravity G { }
force contact C { target = Block  with = ground  stiffness = 1e10 N/m  damping = 1e7 N.s/m }
lift { class = onshore  DAF = 1.3  load = Block }
action Hoist { start at 0 s  do wire W1 rate = -0.1 m/s  until elapsed 0.45 s }
stop when all done
)";

TEST(Verdict, LiftOffDafAgainstClosedForm) {
  const Outcome r = run("liftoff", kLiftOff, kStep);
  const double W = kMass * kG;
  const auto* daf = r.check("DAF", "W1");
  ASSERT_NE(daf, nullptr);
  // The lift-off happens after the wire has stretched by W/k: L at lift-off is shorter by
  // that much (the stiffness grows by 0.1 %, inside the tolerance).
  const double L = kL - W / (kEA / kL);
  const double omega = std::sqrt(kEA / L / kMass);
  EXPECT_NEAR(daf->value, 1 + kV * omega / kG, 0.004 * (kV * omega / kG));
  EXPECT_DOUBLE_EQ(daf->limit, 1.3);
  EXPECT_EQ(daf->status, "PASS");
  EXPECT_NEAR(daf->margin, (1.3 - daf->value) / 1.3, 1e-12);
  // Time of the peak: a quarter period after the tension first reached W.
  const double t_lift = [&] {
    std::ifstream f(r.dir / "timeseries.csv");
    std::string line, cell;
    std::getline(f, line);
    std::stringstream h(line);
    int col = 0, k = 0;
    for (; std::getline(h, cell, ','); ++k)
      if (cell == "W1.tension") col = k;
    double prev_t = 0, prev_T = 0;
    while (std::getline(f, line)) {
      std::stringstream row(line);
      std::vector<double> v;
      while (std::getline(row, cell, ',')) v.push_back(std::atof(cell.c_str()));
      if (v[col] >= W) return prev_t + (W - prev_T) / (v[col] - prev_T) * (v[0] - prev_t);
      prev_t = v[0], prev_T = v[col];
    }
    return -1.0;
  }();
  ASSERT_GT(t_lift, 0);
  EXPECT_NEAR(daf->time_of_worst, t_lift + M_PI / (2 * omega), kStep + 1e-9);
  // The dynamic hook load is that peak, at the same time; it is the wire's maximum too.
  const auto* dyn = r.check("dynamic hook load", "W1");
  ASSERT_NE(dyn, nullptr);
  EXPECT_NEAR(dyn->value, W * daf->value, 1e-6 * W);
  EXPECT_DOUBLE_EQ(dyn->time_of_worst, daf->time_of_worst);
  EXPECT_DOUBLE_EQ(dyn->limit, 80 * kG * 1000);
  EXPECT_EQ(dyn->status, "PASS");
  EXPECT_NEAR(dyn->time_of_worst, r.result.wires[0].time_of_max, kStep + 1e-9);
  const auto* shl = r.check("static hook load x DAF", "W1");
  ASSERT_NE(shl, nullptr);
  EXPECT_NEAR(shl->value, W * 1.3, 1e-6 * W);
  EXPECT_EQ(shl->status, "PASS");
  EXPECT_EQ(r.result.verdict.status, "PASS");
  // summary.json carries the verdict in the documented shape.
  const auto& v = r.summary.at("verdict");
  EXPECT_EQ(v.at("status"), "PASS");
  ASSERT_TRUE(v.at("checks").is_array());
  for (const auto& c : v.at("checks"))
    for (const char* key : {"name", "subject", "value", "limit", "unit", "margin", "time_of_worst", "status"})
      EXPECT_TRUE(c.contains(key)) << key;
  EXPECT_TRUE(v.at("warnings").is_array());
}

TEST(Verdict, HoistOverloaded) {
  // The same lift on a hoist rated 55 tf (539 kN) with a design DAF of 1.1: the planned
  // 50 t × 1.1 passes, the achieved peak 1.228 W does not, nor does the DAF.
  const Outcome r = run("overload", replace(replace(kLiftOff, "SWL = 80 tf", "SWL = 55 tf"), "DAF = 1.3", "DAF = 1.1"), kStep);
  const double W = kMass * kG, swl = 55 * 1000 * kG;
  const auto* shl = r.check("static hook load x DAF", "W1");
  ASSERT_NE(shl, nullptr);
  EXPECT_NEAR(shl->value, 1.1 * W, 1e-6 * W);
  EXPECT_EQ(shl->status, "PASS");
  const auto* dyn = r.check("dynamic hook load", "W1");
  ASSERT_NE(dyn, nullptr);
  EXPECT_EQ(dyn->status, "FAIL");
  EXPECT_NEAR(dyn->margin, (swl - dyn->value) / swl, 1e-12);
  EXPECT_LT(dyn->margin, 0);
  EXPECT_NEAR(dyn->time_of_worst, r.result.wires[0].time_of_max, kStep + 1e-9);
  EXPECT_EQ(r.check("DAF", "W1")->status, "FAIL");
  EXPECT_EQ(r.result.verdict.status, "FAIL");
  EXPECT_EQ(r.summary.at("verdict").at("status"), "FAIL");
}

// ---------------------------------------------------------------------------------------
// Slack sling: a 10 t block hangs on one sling; an upward force F is switched on at t = 0.
// Undamped, the tension is T = W − F (1 − cos ω t): its minimum W − 2F at ω t = π, and, when
// F > W/2, zero first at cos ω t = 1 − W/F. A light damping (ζ = c / (2√(k m)) = 4.7e-4)
// makes the first trough the lowest: W − F (1 + e^(−ζπ/√(1−ζ²))).
const char* kSling = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Hook { fixed = true  point eye = [0, 0, 10] m }
body Block { mass = 10 t  shape = box(2 m, 2 m, 2 m)  point lug = [0, 0, 1] m }
init { Block.position = [0, 0, 0] m }
wire S1 { from = Hook.eye  to = Block.lug  length = 9 m  EA = 90 MN  damping = 0.3 kN.s/m  MBL = 1 MN  safety_factor = 4 }
force gravity G { }
lift { load = Block }
action Push { start at 0 s  do body Block force = [0, 0, FORCE] N  until elapsed 1 s }
stop when all done
)";

TEST(Verdict, SlingStaysTight) {
  const double W = 10e3 * kG, F = 0.3 * W;
  const Outcome r = run("sling_pass", replace(kSling, "FORCE", std::to_string(F)));
  const auto* c = r.check("slack sling", "S1");
  ASSERT_NE(c, nullptr);
  const double k = 90e6 / 9.0, m = 10e3, zeta = 300 / (2 * std::sqrt(k * m)), omega = std::sqrt(k / m);
  EXPECT_NEAR(c->value, W - F * (1 + std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta))), 1e-3 * W);
  EXPECT_NEAR(c->limit, 0.1 * W, 1e-6 * W);  // 10 % of the static tension (the statics: W)
  EXPECT_EQ(c->status, "PASS");
  EXPECT_NEAR(c->time_of_worst, M_PI / (omega * std::sqrt(1 - zeta * zeta)), 1e-3 + 1e-9);
  const auto* load = r.check("sling load", "S1");
  ASSERT_NE(load, nullptr);
  EXPECT_DOUBLE_EQ(load->limit, 1e6 / 4);
  EXPECT_EQ(load->status, "PASS");
  EXPECT_FALSE(r.warned("slack", "S1"));
  EXPECT_EQ(r.result.verdict.status, "PASS");
}

TEST(Verdict, SlingGoesSlack) {
  const double W = 10e3 * kG, F = 0.6 * W;
  const Outcome r = run("sling_fail", replace(kSling, "FORCE", std::to_string(F)));
  const auto* c = r.check("slack sling", "S1");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->value, 0.0);
  EXPECT_EQ(c->status, "FAIL");
  EXPECT_NEAR(c->margin, -1.0, 1e-9);
  const double omega = std::sqrt(90e6 / 9.0 / 10e3);
  EXPECT_NEAR(c->time_of_worst, std::acos(1 - W / F) / omega, 1e-3 + 1e-9);
  EXPECT_TRUE(r.warned("slack", "S1"));  // built in: a wire went slack
  EXPECT_EQ(r.result.verdict.status, "FAIL");
}

// ---------------------------------------------------------------------------------------
// Block tilt: a block hung by one wire from a lug dx off its centre of mass, h above it,
// settles with the lug over the COM: tilt = atan(dx/h).
const char* kTilt = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 2 ms }
body Hook { fixed = true  point eye = [0, 0, 12] m }
body Block { mass = 20 t  shape = box(4 m, 2 m, 2 m)  point lug = [DX, 0, 1] m }
wire W1 { from = Hook.eye  to = Block.lug  length = 10 m  EA = 200 MN  damping = 100 kN.s/m }
force gravity G { }
lift { load = Block }
action Wait { start at 0 s  do normal  until elapsed 2 s }
stop when all done
)";

TEST(Verdict, BlockTiltWithinLimit) {
  const Outcome r = run("tilt_pass", replace(kTilt, "DX", "0.02"));
  const auto* c = r.check("block tilt", "Block");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, std::atan(0.02 / 1.0) / kDeg, 1e-3);
  EXPECT_DOUBLE_EQ(c->limit, 2.0);  // one hoist: 2 deg by default
  EXPECT_EQ(c->unit, "deg");
  EXPECT_EQ(c->status, "PASS");
}

TEST(Verdict, BlockTilting) {
  const Outcome r = run("tilt_fail", replace(kTilt, "DX", "0.05"));
  const auto* c = r.check("block tilt", "Block");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, std::atan(0.05 / 1.0) / kDeg, 1e-3);
  EXPECT_EQ(c->status, "FAIL");
  EXPECT_EQ(r.result.verdict.status, "FAIL");
}

// ---------------------------------------------------------------------------------------
// Load share: a beam on two hoists at distances a and b from its centre of mass carries
// b/(a+b) of the weight on the first (the lever rule); planned 0.5 each.
const char* kShare = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 2 ms }
body Girder { fixed = true  point p1 = [-A, 0, 12] m  point p2 = [B, 0, 12] m }
body Beam { mass = 40 t  shape = box(10 m, 1 m, 1 m)  point l1 = [-A, 0, 0.5] m  point l2 = [B, 0, 0.5] m }
wire W1 { from = Girder.p1  to = Beam.l1  length = 11.5 m  EA = 1000 MN  SWL = 40 tf  share = 0.5 }
wire W2 { from = Girder.p2  to = Beam.l2  length = 11.5 m  EA = 1000 MN  SWL = 40 tf  share = 0.5 }
force gravity G { }
lift { class = inshore  load = Beam }
action Wait { start at 0 s  do normal  until elapsed 1 s }
stop when all done
)";

TEST(Verdict, LoadShareAsPlanned) {
  const Outcome r = run("share_pass", replace_all(replace_all(kShare, "-A", "-3"), "B,", "3,"));
  const auto* c = r.check("load share", "W1");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, 0.5, 1e-3);
  EXPECT_DOUBLE_EQ(c->limit, 0.55);
  EXPECT_EQ(c->status, "PASS");
  // Two hooks: the tilt limit is 3 deg; 40 t inshore is below the table: its first row, warned.
  EXPECT_DOUBLE_EQ(r.check("block tilt", "Beam")->limit, 3.0);
  EXPECT_NEAR(r.check("static hook load x DAF", "W1")->value, 0.5 * 40e3 * kG * 1.12, 1e-6 * 40e3 * kG);
  EXPECT_TRUE(r.warned("daf_table", "Beam"));
}

TEST(Verdict, LoadShareSkewed) {
  const Outcome r = run("share_fail", replace_all(replace_all(kShare, "-A", "-1"), "B,", "3,"));
  const auto* c = r.check("load share", "W1");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, 3.0 / 4.0, 2e-3);
  EXPECT_EQ(c->status, "FAIL");
  EXPECT_EQ(r.check("load share", "W2")->status, "PASS");
}

// ---------------------------------------------------------------------------------------
// Load share over the hanging phase: a 40 t beam rests on a support; two wires at lugs
// x = −4 m and 2 m from its centre of mass haul in together, lift it and, after a hold,
// lower it back. Hanging, W1 carries 2/6 = 1/3 and W2 4/6 = 2/3 (the lever rule). On the
// support, the wires stretch alike and share half and half, which is not the hanging plan:
// the share is judged only from lift-off (the support carries nothing) to set-down.
const char* kPickUp = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Girder { fixed = true  point p1 = [-4, 0, 12] m  point p2 = [2, 0, 12] m }
body Beam { mass = 40 t  shape = box(10 m, 1 m, 1 m)  point l1 = [-4, 0, 0.5] m  point l2 = [2, 0, 0.5] m }
init { Beam.position = [0, 0, 0.5] m }
wire W1 { from = Girder.p1  to = Beam.l1  length = 11 m  EA = 500 MN  damping = 200 kN.s/m  SWL = 40 tf  share = SHARE1 }
wire W2 { from = Girder.p2  to = Beam.l2  length = 11 m  EA = 500 MN  damping = 200 kN.s/m  SWL = 40 tf  share = SHARE2 }
force gravity G { }
force support Ground { target = Beam  with = ground  stiffness = 1e9 N/m^3  damping = 4e6 N.s/m^3 }
lift { class = onshore  DAF = 1.2  load = Beam }
action Up1 { start at 0 s  do wire W1 rate = -0.02 m/s  until elapsed 2 s }
action Up2 { start at 0 s  do wire W2 rate = -0.02 m/s  until elapsed 2 s }
action Hold { start after Up1 & Up2  do normal  until elapsed 1 s }
action Down1 { start after Hold  do wire W1 rate = 0.02 m/s  until elapsed 3 s }
action Down2 { start after Hold  do wire W2 rate = 0.02 m/s  until elapsed 3 s }
stop when all done
)";

// The first and last sampled times at which the support carries nothing (a bounce at the
// set-down counts: the load hangs again for that moment).
std::pair<double, double> hanging_span(const fs::path& dir, const std::string& column) {
  std::ifstream f(dir / "timeseries.csv");
  std::string line, cell;
  std::getline(f, line);
  std::stringstream h(line);
  int col = -1, k = 0;
  for (; std::getline(h, cell, ','); ++k)
    if (cell == column) col = k;
  EXPECT_GE(col, 0) << column;
  double first = -1, last = -1;
  while (std::getline(f, line)) {
    std::stringstream row(line);
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::atof(cell.c_str()));
    if (col >= 0 && v[static_cast<std::size_t>(col)] < 0.5) {
      if (first < 0) first = v[0];
      last = v[0];
    }
  }
  return {first, last};
}

TEST(Verdict, LoadShareJudgedFromLiftOffToSetDown) {
  const Outcome r = run("share_hanging", replace(replace(kPickUp, "SHARE1", "0.3333"), "SHARE2", "0.6667"), 0.001);
  const auto [off, on] = hanging_span(r.dir, "Beam.on_support");
  ASSERT_GT(off, 0);
  ASSERT_GT(on, off);
  for (const char* w : {"W1", "W2"}) {
    const auto* c = r.check("load share", w);
    ASSERT_NE(c, nullptr) << w;
    EXPECT_EQ(c->status, "PASS") << w;
    // Hanging, the lever rule (up to the pitch ringing the tipping lift-off excites: 0.03);
    // on the support the split would have been 1/2.
    EXPECT_NEAR(c->value, std::string(w) == "W1" ? 1.0 / 3.0 : 2.0 / 3.0, 0.03) << w;
    // Within the sampled span (sampled at every step, 1 ms).
    EXPECT_GE(c->time_of_worst, off - 0.001 - 1e-9) << w;
    EXPECT_LE(c->time_of_worst, on + 0.001 + 1e-9) << w;
  }
}

TEST(Verdict, LoadShareOffPlanWhileHanging) {
  // Planned half and half: W2's 2/3 while hanging is over 0.5 + 0.05.
  const Outcome r = run("share_hanging_fail", replace(replace(kPickUp, "SHARE1", "0.5"), "SHARE2", "0.5"), 0.001);
  const auto [off, on] = hanging_span(r.dir, "Beam.on_support");
  const auto* c = r.check("load share", "W2");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->status, "FAIL");
  EXPECT_NEAR(c->value, 2.0 / 3.0, 0.03);
  EXPECT_GE(c->time_of_worst, off - 0.001 - 1e-9);
  EXPECT_LE(c->time_of_worst, on + 0.001 + 1e-9);
  EXPECT_EQ(r.check("load share", "W1")->status, "PASS");
}

// ---------------------------------------------------------------------------------------
// Windows: a block on a revolute joint is turned 10° (Turn, 1 s at 10 deg/s), held there
// 0.5 s (Hold) and turned back (Back). The tilt is the joint angle, exactly.
const char* kTurn = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Base { fixed = true }
body Block { mass = 10 t  shape = box(4 m, 2 m, 2 m) }
joint J { kind = revolute  parent = Base  child = Block  axis = [1, 0, 0]  origin = [0, 0, 5] m }
force gravity G { }
lift { load = Block  tilt_limit = 2 deg  WINDOW }
action Turn { start at 0.5 s  do joint J rate = 10 deg/s, ki = 0  until J.angle reaches 10 deg }
action Hold { start after Turn  do normal  until elapsed 0.5 s }
action Back { start after Hold  do joint J rate = -10 deg/s, ki = 0  until J.angle reaches 0 deg }
action Rest { start after Back  do normal  until elapsed 0.5 s }
stop when all done
)";

TEST(Verdict, WindowJudgesTheCheckOutsideTheNamedActions) {
  // Turn and Back are excused, the hold between them is not: 10° > 2° from Turn's end.
  const Outcome r = run("window_fail", replace(kTurn, "WINDOW", "window tilt { except = [Turn, Back] }"), 0.01);
  const auto* c = r.check("block tilt", "Block");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, 10.0, 1e-6);
  EXPECT_EQ(c->status, "FAIL");
  EXPECT_EQ(c->window, "except during Turn, Back");
  const double turned = r.result.actions[0].end;
  EXPECT_NEAR(turned, 1.5, 1e-3);
  EXPECT_GE(c->time_of_worst, turned - 1e-9);  // the first instant outside Turn
  EXPECT_LE(c->time_of_worst, turned + 1e-3 + 1e-9);
  EXPECT_EQ(r.summary.at("verdict").at("checks").at(0).at("window"), "except during Turn, Back");
  EXPECT_EQ(r.result.verdict.status, "FAIL");
  // Without a window the same tilt fails at once.
  const Outcome always = run("window_none", replace(kTurn, "WINDOW", ""), 0.01);
  EXPECT_NEAR(always.check("block tilt", "Block")->value, 10.0, 1e-6);
  EXPECT_EQ(always.check("block tilt", "Block")->window, "");
}

TEST(Verdict, WindowExcusesTheCheckInsideTheNamedActions) {
  // The hold is excused too: outside the three actions the block is level.
  const Outcome r = run("window_pass", replace(kTurn, "WINDOW", "window tilt { except = [Turn, Hold, Back] }"), 0.01);
  const auto* c = r.check("block tilt", "Block");
  ASSERT_NE(c, nullptr);
  EXPECT_LT(c->value, 1e-6);
  EXPECT_EQ(c->status, "PASS");
  EXPECT_EQ(r.result.verdict.status, "PASS");
  // `during`: judged only while Rest is under way, after the block came back level.
  const Outcome d = run("window_during", replace(kTurn, "WINDOW", "window tilt { during = [Rest] }"), 0.01);
  EXPECT_LT(d.check("block tilt", "Block")->value, 1e-6);
  EXPECT_GE(d.check("block tilt", "Block")->time_of_worst, d.result.actions[2].end - 1e-9);
  EXPECT_EQ(d.check("block tilt", "Block")->status, "PASS");
}

TEST(Verdict, WindowsInTheLanguage) {
  Shipped s;
  auto diags = [&](const std::string& name, const std::string& window) {
    std::string d;
    load(s, "window_" + name, replace(kTurn, "WINDOW", window), d);
    return d;
  };
  EXPECT_EQ(diags("ok", "window tilt share { during = [Turn] }  window DAF { except = Hold }"), "");
  EXPECT_NE(diags("key", "window tilts { except = [Turn] }").find("did you mean 'tilt'"), std::string::npos);
  EXPECT_NE(diags("action", "window tilt { except = [Trun] }").find("undefined action 'Trun'"), std::string::npos);
  EXPECT_NE(diags("action", "window tilt { except = [Trun] }").find("did you mean 'Turn'"), std::string::npos);
  EXPECT_NE(diags("both", "window tilt { except = [Turn]  during = [Hold] }").find("[L03]"), std::string::npos);
  EXPECT_NE(diags("none", "window tilt { }").find("[L04]"), std::string::npos);
  EXPECT_NE(diags("value", "window tilt { except = 3 s }").find("[L08]"), std::string::npos);
  EXPECT_NE(diags("twice", "window tilt { except = [Turn] }  window tilt { except = [Back] }").find("[L03]"),
            std::string::npos);
  EXPECT_NE(diags("unnamed", "window { except = [Turn] }").find("[L01]"), std::string::npos);
  EXPECT_NE(diags("setting", "window tilt { excpt = [Turn] }").find("did you mean 'except'"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// Clearance: a box falls freely (nothing holds it, no contact) towards a fixed quay whose
// top face is 5 m below its bottom face: gap = 5 − g t²/2, face to face (exact).
const char* kFall = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Quay { fixed = true  shape = box(20 m, 20 m, 2 m) }
body Block { mass = 5 t  shape = box(2 m, 2 m, 2 m) }
init { statics = off  Block.position = [0, 0, 7] m }
lift { load = Block  clearance Block Quay { min = 1 m } }
action Fall { start at 0 s  do normal  until elapsed DURATION s }
stop when all done
)";

TEST(Verdict, ClearanceKept) {
  const Outcome r = run("clear_pass", replace(kFall, "DURATION", "0.8"));
  const auto* c = r.check("clearance", "Block - Quay");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, 5 - 0.5 * kG * 0.8 * 0.8, 1e-6);
  EXPECT_NEAR(c->time_of_worst, 0.8, 1e-3 + 1e-9);
  EXPECT_DOUBLE_EQ(c->limit, 1.0);
  EXPECT_EQ(c->status, "PASS");
}

// The shapes are where they sit: the block's centre of mass 0.5 m below its origin puts its
// box (centred on the centre of mass by default) 0.5 m lower; shape_centre = [0, 0, 0] m puts
// it back about the origin.
TEST(Verdict, ClearanceIsBetweenTheShapesWhereTheySit) {
  const std::string low = replace(replace(kFall, "DURATION", "0.8"), "box(2 m, 2 m, 2 m) }", "box(2 m, 2 m, 2 m)  com = [0, 0, -0.5] m }");
  const Outcome a = run("clear_com", low);
  const auto* c = a.check("clearance", "Block - Quay");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, 4.5 - 0.5 * kG * 0.8 * 0.8, 1e-6);
  const Outcome b = run("clear_centre", replace(low, "com = [0, 0, -0.5] m", "com = [0, 0, -0.5] m  shape_centre = [0, 0, 0] m"));
  const auto* d = b.check("clearance", "Block - Quay");
  ASSERT_NE(d, nullptr);
  EXPECT_NEAR(d->value, 5 - 0.5 * kG * 0.8 * 0.8, 1e-6);
}

// The same fall against the deck of an instance, named with its dots.
TEST(Verdict, ClearanceToABodyOfAnInstance) {
  std::string text = replace(kFall, "DURATION", "0.8");
  text = replace(text, "body Quay { fixed = true  shape = box(20 m, 20 m, 2 m) }",
                 "template quay() { body deck { fixed = true  shape = box(20 m, 20 m, 2 m) } }\ninstance Q = quay()");
  text = replace(text, "clearance Block Quay", "clearance Block Q.deck");
  const Outcome r = run("clear_instance", text);
  const auto* c = r.check("clearance", "Block - Q.deck");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, 5 - 0.5 * kG * 0.8 * 0.8, 1e-6);
  EXPECT_EQ(c->status, "PASS");
}

TEST(Verdict, BodiesCollide) {
  // The block passes through the quay: the bound is |z| − 2 m, deepest (−2 m) when the two
  // centres meet, at t = √(2·7 m/g).
  const Outcome r = run("clear_fail", replace(kFall, "DURATION", "1.5"));
  const auto* c = r.check("clearance", "Block - Quay");
  ASSERT_NE(c, nullptr);
  const double t_meet = std::sqrt(2 * 7.0 / kG);
  EXPECT_NEAR(c->value, -2.0, kG * t_meet * 1e-3);
  EXPECT_EQ(c->status, "FAIL");
  EXPECT_NEAR(c->time_of_worst, t_meet, 1e-3 + 1e-9);
  EXPECT_EQ(r.result.verdict.status, "FAIL");
}

// ---------------------------------------------------------------------------------------
// Built-in warnings with nothing declared: a guard that fires, a tension over the MBL, a
// body whose speed jumps between steps (200 N on 1 kg: 2 m/s in a 10 ms step, 20 g; 20 m/s
// at the end, within the run's divergence bound of 100 m/s).
TEST(Verdict, BuiltInWarnings) {
  const Outcome r = run("warnings", R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 10 ms }
body Hook { fixed = true  point eye = [0, 0, 10] m }
body Block { mass = 10 t  shape = box(2 m, 2 m, 2 m)  point lug = [0, 0, 1] m }
body Pebble { mass = 1 kg  shape = sphere(0.1 m) }
init { Block.position = [0, 0, 0] m  statics = off  Pebble.position = [50, 0, 0] m }
wire S1 { from = Hook.eye  to = Block.lug  length = 9 m  EA = 90 MN  MBL = 50 kN }
force gravity G { }
action Kick { start at 0.5 s  do body Pebble force = [200, 0, 0] N  until elapsed 0.1 s }
guard Heavy when S1.tension > 60 kN hold 0.05 s
action After { start after Heavy  do normal  until elapsed 0.1 s }
stop when all done
)");
  EXPECT_TRUE(r.warned("guard", "Heavy"));
  EXPECT_TRUE(r.warned("over_mbl", "S1"));
  EXPECT_TRUE(r.warned("jump", "Pebble"));
  EXPECT_FALSE(r.warned("jump", "Block"));
  for (const auto& w : r.result.verdict.warnings) {
    if (w.kind == "jump") {
      EXPECT_NEAR(w.time, 0.51, 0.011);  // the first step with the force
    }
  }
  EXPECT_EQ(r.summary.at("verdict").at("warnings").size(), r.result.verdict.warnings.size());
}

// ---------------------------------------------------------------------------------------
// Energy jumps: a 1 t rotor (I_zz = 500 kg·m², its centre on the axis, so its origin never
// moves and the speed watch sees nothing) is driven to 10 rad/s. At once, its energy jumps
// by ½ I ω²/m = 25 J/kg in one step of 10 ms, more than forces of 10 g could give it at
// that speed, 10 g · √(2·25 J/kg) · 10 ms = 6.9 J/kg. Ramped at 2 rad/s² it changes by
// I ω dω/m ≤ 0.02 J/kg a step; a body falling freely trades potential for kinetic energy
// and keeps its sum.
const char* kRotor = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 10 ms }
body Base { fixed = true }
body Rotor { mass = 1 t  shape = cylinder(1 m, 0.5 m)  inertia = [260, 260, 500] kg.m^2 }
joint J { kind = revolute  parent = Base  child = Rotor  axis = [0, 0, 1]  origin = [0, 0, 2] m }
body Stone { mass = 100 kg  shape = sphere(0.2 m) }
init { statics = off  Stone.position = [20, 0, 30] m }
force gravity G { }
action Spin { start at 0.5 s  do joint J rate = 10 rad/s, ki = 0 RAMP  until elapsed 1 s }
stop when all done
)";

TEST(Verdict, EnergyJumpOfADriveStartingAtOnce) {
  const Outcome r = run("energy_jump", replace(kRotor, "RAMP", ""));
  EXPECT_TRUE(r.warned("energy_jump", "Rotor"));
  EXPECT_FALSE(r.warned("jump", "Rotor"));  // the speed of its origin never changes
  for (const auto& w : r.result.verdict.warnings)
    if (w.kind == "energy_jump" && w.subject == "Rotor") {
      EXPECT_NEAR(w.time, 0.51, 0.01 + 1e-9);  // the first step of the drive
      EXPECT_NE(w.message.find("25"), std::string::npos) << w.message;
    }
  EXPECT_FALSE(r.warned("energy_jump", "Stone"));  // 2 s of free fall: 19.6 m/s, its energy kept
}

TEST(Verdict, NoEnergyJumpOfARampedDrive) {
  const Outcome r = run("energy_ramp", replace(kRotor, "RAMP", ", accel = 2 rad/s^2"));
  EXPECT_FALSE(r.warned("energy_jump", "Rotor"));
  EXPECT_FALSE(r.warned("energy_jump", "Stone"));
  EXPECT_FALSE(r.warned("jump", "Stone"));
}

// ---------------------------------------------------------------------------------------
// Drive efforts: a 100 kg arm (COM 1 m out) held horizontal needs m g d = 980.7 N.m; a 2 t
// block on two parts of wire pulls W/2 on the lead line (sheave efficiency 1).
const char* kDrives = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 1 ms }
body Base { fixed = true  point top = [0, 0, 10] m }
body Arm { mass = 100 kg  shape = box(2 m, 0.1 m, 0.1 m)  com = [1, 0, 0] m }
joint J { kind = revolute  parent = Base  child = Arm  axis = [0, -1, 0]  origin = [0, 0, 20] m  max_torque = TORQUE }
body Block { mass = 2000 kg  shape = box(2 m, 2 m, 1 m)  point hook = [0, 0, 0.5] m }
wire W { from = Base.top  to = Block.hook  length = 5 m  EA = 100 MN  parts = 2  max_line_pull = 20 kN }
force gravity G { }
action HoldJ { start at 0 s  do joint J rate = 0 deg/s, ki = 0  until elapsed 0.5 s }
stop when all done
)";

TEST(Verdict, DriveEffortsWithinCapacity) {
  const Outcome r = run("drives_pass", replace(kDrives, "TORQUE", "2 kN.m"));
  const auto* j = r.check("joint effort", "J");
  ASSERT_NE(j, nullptr);
  EXPECT_NEAR(j->value, 100 * kG * 1.0, 1e-3 * 100 * kG);
  EXPECT_DOUBLE_EQ(j->limit, 2000);
  EXPECT_EQ(j->unit, "N.m");
  EXPECT_EQ(j->status, "PASS");
  const auto* w = r.check("winch line pull", "W");
  ASSERT_NE(w, nullptr);
  EXPECT_NEAR(w->value, 2000 * kG / 2, 1e-3 * 2000 * kG);
  EXPECT_EQ(w->status, "PASS");
}

TEST(Verdict, DriveOverCapacity) {
  Shipped s;
  std::string diags;
  const dsl::LoadResult l = load(s, "drives_fail", replace(kDrives, "TORQUE", "900 N.m"), diags);
  ASSERT_EQ(l.diagnostics.error_count(), 0u) << diags;
  runtime::Simulation sim = s.simulation(l);
  runtime::RunOptions o;
  const runtime::RunResult r = sim.run(o);
  bool found = false;
  for (const auto& c : r.verdict.checks)
    if (c.name == "joint effort" && c.subject == "J") {
      found = true;
      EXPECT_GE(c.value, 900 * (1 - 1e-9));
      EXPECT_LE(c.margin, 1e-9);
    }
  EXPECT_TRUE(found);
}

// ---------------------------------------------------------------------------------------
TEST(Verdict, DesignDafTable) {
  // DNV-ST-N001 / Noble Denton 0027/ND, in air (REFERENCES.md).
  using plugin::LiftClass;
  EXPECT_DOUBLE_EQ(plugin::design_daf(LiftClass::offshore, 200), 1.25);
  EXPECT_DOUBLE_EQ(plugin::design_daf(LiftClass::inshore, 200), 1.12);
  EXPECT_DOUBLE_EQ(plugin::design_daf(LiftClass::onshore, 800), 1.05);
  EXPECT_DOUBLE_EQ(plugin::design_daf(LiftClass::offshore, 800), 1.20);
  EXPECT_DOUBLE_EQ(plugin::design_daf(LiftClass::inshore, 2000), 1.08);
  EXPECT_DOUBLE_EQ(plugin::design_daf(LiftClass::onshore, 3500), 1.03);
  EXPECT_DOUBLE_EQ(plugin::design_daf(LiftClass::offshore, 3500), 1.10);
  bool below = false;
  plugin::design_daf(LiftClass::offshore, 50, &below);
  EXPECT_TRUE(below);
}

TEST(Verdict, LanguageChecksCapacities) {
  Shipped s;
  auto diags = [&](const std::string& name, const std::string& body) {
    std::string d;
    load(s, name, std::string(R"(
body Crane { fixed = true  point top = [0, 0, 22] m }
body Block { mass = 50 t  shape = box(2 m, 2 m, 2 m)  point hook = [0, 0, 1] m }
)") + body + "\naction A { start at 0 s  do normal  until elapsed 1 s }\n", d);
    return d;
  };
  EXPECT_NE(diags("swl_mass", "wire W1 { from = Crane.top  to = Block.hook  length = 20 m  EA = 1 MN  SWL = 50 t }")
                .find("[L08]"), std::string::npos);
  EXPECT_NE(diags("class", "lift { class = offsore }").find("did you mean 'offshore'"), std::string::npos);
  EXPECT_NE(diags("load", "lift { load = Blok }").find("undefined body 'Blok'"), std::string::npos);
  EXPECT_NE(diags("two", "lift { }\nlift { }").find("[L03]"), std::string::npos);
  EXPECT_NE(diags("daf", "lift { DAF = 0.9 }").find("[L07]"), std::string::npos);
  EXPECT_NE(diags("clear", "lift { clearance Block { min = 1 m } }").find("names two bodies"), std::string::npos);
  EXPECT_NE(diags("clear_dot", "lift { clearance Block Crane.top { min = 1 m } }").find("undefined body 'Crane.top'"),
            std::string::npos);
  EXPECT_NE(diags("dotted", "body Crane.x { mass = 1 t }").find("the names of a 'body' block have no dots"),
            std::string::npos);
  EXPECT_NE(diags("sf", "wire W1 { from = Crane.top  to = Block.hook  length = 20 m  EA = 1 MN  MBL = 2 MN  safety_factr = 3 }")
                .find("did you mean 'safety_factor'"), std::string::npos);
  EXPECT_EQ(diags("ok", "wire W1 { from = Crane.top  to = Block.hook  length = 20 m  EA = 1 MN  SWL = 50 tf }\n"
                        "body Hook2 { mass = 1 t  shape = sphere(0.5 m)  SWL = 100 tf }\n"
                        "lift { class = offshore  DAF = 1.2  load = Block  rigging = 2 t  tilt_limit = 1 deg\n"
                        "       clearance Block Crane { min = 0.5 m } }"),
            "");
}

#ifdef SCN_CLI_PATH
int cli(const std::string& args) {
  const std::string cmd = std::string(SCN_CLI_PATH) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WEXITSTATUS(status);
}

fs::path scenario_file(const std::string& name, const std::string& text) {
  const fs::path file = test::scratch("verdict_cli_src_" + name) / (name + ".scn");
  std::ofstream(file) << text;
  return file;
}

TEST(Verdict, ExitCodes) {
  const fs::path out = test::scratch("verdict_cli");
  EXPECT_EQ(cli("run -q " + scenario_file("cli_pass", kLiftOff).string() + " -o " + out.string() + "/pass"), 0);
  const std::string fail = replace(kLiftOff, "SWL = 80 tf", "SWL = 55 tf");
  EXPECT_EQ(cli("run -q " + scenario_file("cli_fail", fail).string() + " -o " + out.string() + "/fail"), 3);
  std::ifstream f(out / "fail" / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(f).at("verdict").at("status"), "FAIL");
  const std::string bad = replace(kLiftOff, "SWL = 80 tf", "SWL = 80 t");
  EXPECT_EQ(cli("run -q " + scenario_file("cli_bad", bad).string() + " -o " + out.string() + "/bad"), 1);
  EXPECT_EQ(cli("run -q " + (out / "missing.scn").string()), 2);
}
#endif

}  // namespace
