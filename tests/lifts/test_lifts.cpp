// The crane and rigging library (stdlib/cranes.scn) and section 5.2 of Ku & Ha (2016)
// (examples/goliath_turnover.scn) with the shipped plug-ins: load shares of multi-hook rigs
// against the lever rule, sling tensions against the spreader's geometry, the turnover's
// lift-off, sequence, 180° turn and set-down, and the wire actor's `line_speed`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "scn/dsl/frontend.hpp"
#include "scn/dsl/manifests.hpp"
#include "scn/dsl/plan.hpp"
#include "scn/plugin/export.hpp"
#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/runtime/simulation.hpp"
#include "scn_test/results.hpp"
#include "scn_test/shipped.hpp"


using namespace scn;
using test::action;
using test::Series;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;

// The shipped plug-ins, loading scenario text or an example with the source tree's stdlib.
struct Shipped : test::Shipped {
  dsl::LoadResult load_text(const std::string& name, const std::string& text) const {
    return dsl::load_text(name, text, options());
  }
  dsl::LoadResult load_example(const std::string& name) const { return example(name); }
};

std::map<std::string, double> static_tensions(const runtime::Simulation& sim) {
  std::map<std::string, double> t;
  for (const auto& w : sim.statics().result.wires) t[w.name] = w.tension;
  return t;
}

// Two goliaths carry a block on three hooks (a determinate rig: four hooks on one rigid
// block would share by their stiffnesses too): GC1's upper and lower hooks at the aft lugs
// (−15.5, ∓8) m, GC2's upper hook at the fore lug (15.5, 0) m; GC2's lower hook hangs empty.
// Lever rule with the centre of gravity at (3, 2) m: fore F_C·31 = W·18.5; aft
// F_A + F_B = W − F_C and 8·(F_B − F_A) = 2·W. Each grommet carries its lug's share, each
// hoist rope half of its hook's load plus the hook, the loader and its grommet.
const char* kThreeHooks = R"(
import std.cranes
gravity = [0, 0, -9.80665] m/s^2
instance GC1 = goliath(x0 = -15.5 m, upper_y = -8 m, lower_y = 8 m, rope_length = 50 m, lower_rope_length = 42 m)
instance GC2 = goliath(x0 = 15.5 m, upper_y = 0 m, lower_y = 8 m, rope_length = 50 m, lower_rope_length = 42 m)
body Block {
  mass = 800 t
  shape = box(30 m, 20 m, 12 m)
  com = [3, 2, 0] m
  inertia = [3.6e7, 6.9e7, 8.7e7] kg.m^2
  point lug_a = [-15.5, -8, 0] m
  point lug_b = [-15.5, 8, 0] m
  point lug_c = [15.5, 0, 0] m
}
instance BL1 = block_loader(hook = GC1.hook_u.shackle, lug = Block.lug_a, guess = [-15.5, -8, 25] m)
instance BL2 = block_loader(hook = GC1.hook_l.shackle, lug = Block.lug_b, guess = [-15.5, 8, 25] m)
instance BL3 = block_loader(hook = GC2.hook_u.shackle, lug = Block.lug_c, guess = [15.5, 0, 25] m)
force gravity G { }
init { Block.position = [0, 0, 17] m }
action Hold { start at 0 s  do normal  until elapsed 1 s }
stop when all done
)";

TEST(LiftsStatics, ThreeHooksShareTheBlockByTheLeverRule) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load_text("three_hooks.scn", kThreeHooks);
  ASSERT_EQ(loaded.diagnostics.error_count(), 0u);
  runtime::Simulation sim(runtime::compile(loaded.doc, &loaded.sources, shipped.manifests), shipped.factories());
  ASSERT_TRUE(sim.statics().solved);
  ASSERT_TRUE(sim.statics().result.converged);
  auto T = static_tensions(sim);
  const double W = 800e3 * kG;
  const double FC = W * 18.5 / 31.0, FB = 0.5 * (W - FC + W / 4), FA = 0.5 * (W - FC - W / 4);
  const std::map<std::string, std::pair<double, std::string>> lugs = {
      {"BL1", {FA, "GC1.hoist_u"}}, {"BL2", {FB, "GC1.hoist_l"}}, {"BL3", {FC, "GC2.hoist_u"}}};
  const double below_hook = (12e3 + 10e3) * kG, hook = 25e3 * kG;  // loader (head + shoe), hook block
  double total = 0;
  for (const auto& [bl, lug] : lugs) {
    const auto& [F, hoist] = lug;
    EXPECT_NEAR(T.at(bl + ".grommet"), F, 0.01 * F) << bl;
    EXPECT_NEAR(T.at(bl + ".link"), F + below_hook, 0.01 * F) << bl;
    for (const char* n : {"1", "2"}) {
      const double rope = 0.5 * (F + below_hook + hook);
      EXPECT_NEAR(T.at(hoist + n), rope, 0.01 * rope) << hoist << n;
      total += T.at(hoist + n);
    }
  }
  // The empty hook: each of its ropes carries half the hook block.
  EXPECT_NEAR(T.at("GC2.hoist_l1"), hook / 2, 1e-3 * hook);
  EXPECT_NEAR(total, W + 3 * (below_hook + hook), 1e-6 * W);  // the ropes carry everything
}

// A spreader beam on one hook: the bottom slings hang plumb over lugs `spread` apart and each
// carries half the load; the top slings from the hook point to the beam's ends are inclined,
// cos α = h / L with h = sqrt(L² − (spread/2)²), and carry (W + beam) / (2 cos α).
const char* kSpreader = R"(
import std.cranes
gravity = [0, 0, -9.80665] m/s^2
body Crane { fixed = true  point hook = [0, 0, 40] m }
body Load {
  mass = 200 t
  shape = box(12 m, 6 m, 4 m)
  point a = [-6, 0, 2] m
  point b = [6, 0, 2] m
}
instance SB = spreader(hook = Crane.hook, lug_a = Load.a, lug_b = Load.b, guess = [0, 0, 33] m,
                       spread = 12 m, mass = 20 t, top_length = 10 m, bottom_length = 6 m, EA = 2000 MN)
force gravity G { }
init { Load.position = [0, 0, 25] m }
action Hold { start at 0 s  do normal  until elapsed 1 s }
stop when all done
)";

TEST(LiftsStatics, SpreaderSlingTensionsFromItsGeometry) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load_text("spreader.scn", kSpreader);
  ASSERT_EQ(loaded.diagnostics.error_count(), 0u);
  runtime::Simulation sim(runtime::compile(loaded.doc, &loaded.sources, shipped.manifests), shipped.factories());
  ASSERT_TRUE(sim.statics().result.converged);
  auto T = static_tensions(sim);
  const double W = 200e3 * kG, beam = 20e3 * kG;
  EXPECT_NEAR(T.at("SB.bottom_a"), W / 2, 0.01 * W / 2);
  EXPECT_NEAR(T.at("SB.bottom_b"), W / 2, 0.01 * W / 2);
  const double L = 10.0, half = 6.0, cos_a = std::sqrt(L * L - half * half) / L;
  const double top = (W + beam) / (2 * cos_a);
  EXPECT_NEAR(T.at("SB.top_a"), top, 0.01 * top);
  EXPECT_NEAR(T.at("SB.top_b"), top, 0.01 * top);
}

// Every template of the library instantiates without diagnostics.
TEST(LiftsLibrary, EveryTemplateInstantiates) {
  Shipped shipped;
  const dsl::LoadResult r = shipped.load_text("all.scn", R"(
import std.cranes
body Lugs { fixed = true  point a = [0, 0, 0] m  point b = [10, 0, 0] m }
instance GC = goliath()
instance BL = block_loader(hook = GC.hook_u.shackle, lug = Lugs.a)
instance S = sling(from = GC.hook_l.shackle, to = Lugs.b, parts = 2, MBL = 12 MN)
instance SP = spreader(hook = GC.hook_l.shackle, lug_a = Lugs.a, lug_b = Lugs.b)
instance FC = floating_crane()
instance B = barge(guess = [0, 60, 0] m)
)");
  EXPECT_EQ(r.diagnostics.error_count(), 0u);
  EXPECT_EQ(r.diagnostics.warning_count(), 0u);
  for (const char* w : {"GC.hoist_u1", "GC.hoist_u2", "GC.hoist_l1", "GC.hoist_l2", "BL.link", "BL.grommet", "S.leg",
                        "SP.top_a", "SP.bottom_b", "FC.main_hoist", "FC.aux_hoist"})
    EXPECT_NE(r.doc.model.wire(w), nullptr) << w;
  for (const char* j : {"GC.travel", "GC.upper_traverse", "GC.lower_traverse", "BL.pin", "FC.luffing"})
    EXPECT_NE(r.doc.model.joint(j), nullptr) << j;
  ASSERT_NE(r.doc.model.wire("S.leg"), nullptr);
  EXPECT_EQ(r.doc.model.wire("S.leg")->parts, 2);
  EXPECT_EQ(r.doc.model.wire("GC.hoist_u1")->parts, 8);
}

// `rate` is the hook speed, `line_speed` the rope speed at the drum: n times the hook speed.
const char* kLineRate = R"(
gravity = [0, 0, -9.80665] m/s^2
body Top { fixed = true  point p = [0, 0, 30] m }
body Load { mass = 10 t  shape = box(1 m, 1 m, 1 m)  point eye = [0, 0, 0.5] m }
wire W { from = Top.p  to = Load.eye  length = 20 m  EA = 100 MN  type = wire  parts = 8 }
force gravity G { }
init { Load.position = [0, 0, 9.5] m }
action Up { start at 0 s  do wire W line_speed = -8 m/min  until W.length reaches 18 m }
action Down { start after Up  do wire W rate = 1 m/min  until W.length reaches 19 m }
stop when all done
)";

TEST(LiftsWireActor, LineRateIsPartsTimesTheHookSpeed) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load_text("line_speed.scn", kLineRate);
  ASSERT_EQ(loaded.diagnostics.error_count(), 0u);
  const dsl::Plan plan = dsl::make_plan(loaded.doc, shipped.manifests);
  ASSERT_EQ(plan.actions.size(), 2u);
  ASSERT_TRUE(plan.actions[0].duration);
  EXPECT_NEAR(*plan.actions[0].duration, 2.0 / (8.0 / 8.0) * 60.0, 1e-9);  // 2 m at 1 m/min hook speed
  EXPECT_NEAR(*plan.actions[1].duration, 60.0, 1e-9);
  runtime::Simulation sim(runtime::compile(loaded.doc, &loaded.sources, shipped.manifests), shipped.factories());
  runtime::RunOptions o;
  o.output_dir = scn::test::scratch("lifts_line_speed").string();
  o.record_interval = 1.0;
  const runtime::RunResult r = sim.run(o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_NEAR(r.actions[0].end - r.actions[0].start, 120.0, 1e-3);
  EXPECT_NEAR(r.actions[1].end - r.actions[1].start, 60.0, 1e-3);
}

TEST(LiftsWireActor, RateAndLineRateTogetherOrNeitherIsAnError) {
  Shipped shipped;
  std::string both = kLineRate, neither = kLineRate;
  both.replace(both.find("line_speed = -8 m/min"), 21, "line_speed = -8 m/min, rate = -1 m/min");
  neither.replace(neither.find("line_speed = -8 m/min"), 21, "type = wire");
  for (const std::string& text : {both, neither}) {
    const dsl::LoadResult r = shipped.load_text("bad.scn", text);
    ASSERT_EQ(r.diagnostics.error_count(), 1u);
    EXPECT_EQ(r.diagnostics.all().front().code, "L04");
    EXPECT_NE(r.diagnostics.all().front().message.find("line_speed"), std::string::npos);
  }
}

double latest_end(const runtime::RunResult& r, std::initializer_list<const char*> ids) {
  double t = -1;
  for (const char* id : ids) t = std::max(t, action(r, id).end);
  return t;
}

TEST(LiftsExamples, GoliathTurnoverLintsCleanAndPlansItsTimeline) {
  Shipped shipped;
  const dsl::LoadResult r = shipped.load_example("goliath_turnover.scn");
  EXPECT_EQ(r.diagnostics.error_count(), 0u) << test::diagnostics(r);
  EXPECT_EQ(r.diagnostics.warning_count(), 0u);
  const dsl::Plan plan = dsl::make_plan(r.doc, shipped.manifests);
  // Kinematic phases: lift 18.5 m at 4 m/min hook speed (line speed 32 m/min over 8 parts),
  // travel 60 m at 20 m/min, turnover 16 m at 4 m/min, lead-out 8 m at 4 m/min, 16 m in,
  // set-down 18.5 m; four pauses of 30 s.
  const double lift = 18.5 / 4.0 * 60, travel = 60.0 / 20.0 * 60, half = 16.0 / 4.0 * 60, lead = 8.0 / 4.0 * 60;
  const double expected = lift + 30 + travel + 30 + half + 30 + lead + half + 30 + lift;
  std::map<std::string, const dsl::PlannedAction*> by_id;
  for (const auto& a : plan.actions) by_id[a.id] = &a;
  ASSERT_TRUE(by_id.at("S1")->start && by_id.at("S1")->duration);
  EXPECT_NEAR(*by_id.at("S1")->start + *by_id.at("S1")->duration, expected, 1e-6);
  EXPECT_NEAR(*by_id.at("U1")->duration, lift, 1e-9);
  EXPECT_NEAR(*by_id.at("T1")->start, lift + 30, 1e-9);
}

TEST(LiftsExamples, GoliathTurnoverSectionFiveTwo) {
  SCN_TEST_FULL_RUN();
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load_example("goliath_turnover.scn");
  ASSERT_EQ(loaded.diagnostics.error_count(), 0u) << test::diagnostics(loaded);
  runtime::Simulation sim(runtime::compile(loaded.doc, &loaded.sources, shipped.manifests), shipped.factories());
  // At rest on the trestles before the lift: the supports carry the block, the grommets are slack.
  ASSERT_TRUE(sim.statics().result.converged);
  ASSERT_EQ(sim.statics().contacts.size(), 1u);
  const double W = 800e3 * kG;
  EXPECT_NEAR(sim.statics().contacts[0].load, W, 1e-6 * W);
  runtime::RunOptions o;
  const fs::path out = scn::test::scratch("lifts_goliath_turnover");
  o.output_dir = out.string();
  o.record_interval = 1.0;
  const runtime::RunResult r = sim.run(o);
  ASSERT_TRUE(r.ok) << r.error;
  for (const auto& a : r.actions) EXPECT_EQ(a.outcome, scenario::ActionOutcome::kDone) << a.id;

  // The sequence of the script: each phase starts 30 s after the last action it waits for.
  const double lifted = latest_end(r, {"U1", "U2", "U3", "U4", "L1", "L2", "L3", "L4"});
  for (const char* id : {"T1", "T2"}) EXPECT_NEAR(action(r, id).start, lifted + 30, 1e-6) << id;
  const double travelled = latest_end(r, {"T1", "T2"});
  for (const char* id : {"D1", "D2", "D3", "D4", "M1", "M2"}) EXPECT_NEAR(action(r, id).start, travelled + 30, 1e-6) << id;
  const double half = latest_end(r, {"D1", "D2", "D3", "D4", "M1", "M2"});
  for (const char* id : {"P1", "P2"}) EXPECT_NEAR(action(r, id).start, half + 30, 1e-6) << id;
  const double led = latest_end(r, {"P1", "P2"});
  for (const char* id : {"E1", "E2", "E3", "E4", "N1", "N2"}) EXPECT_NEAR(action(r, id).start, led, 1e-6) << id;
  const double turned = latest_end(r, {"E1", "E2", "E3", "E4", "N1", "N2"});
  for (const char* id : {"S1", "S2", "S3", "S4", "S5", "S6", "S7", "S8"})
    EXPECT_NEAR(action(r, id).start, turned + 30, 1e-6) << id;
  // The hoists are kinematic: 18.5 m at 32 m/min over 8 parts, 277.5 s. Of eight ends in
  // one instant some are seen a poll or two (0.1 s each) after their crossing.
  for (const char* id : {"U1", "U2", "U3", "U4", "L1", "L2", "L3", "L4", "S1", "S2", "S3", "S4", "S5", "S6", "S7", "S8"}) {
    EXPECT_GE(action(r, id).end - action(r, id).start, 277.5 - 1e-3) << id;
    EXPECT_LE(action(r, id).end - action(r, id).start, 277.5 + 0.25) << id;
  }
  // The set-down is confirmed by the support load, not by the minute's timeout.
  EXPECT_LT(action(r, "Landed").end - action(r, "Landed").start, 59.0);

  // Lift-off detected once, while the hoists haul in, after the slack is taken up.
  const auto lo = std::find_if(r.guard_firings.begin(), r.guard_firings.end(), [](const auto& g) { return g.first == "LiftOff"; });
  ASSERT_NE(lo, r.guard_firings.end());
  EXPECT_EQ(lo->second, 1);
  const auto ov = std::find_if(r.guard_firings.begin(), r.guard_firings.end(), [](const auto& g) { return g.first == "Overload"; });
  ASSERT_NE(ov, r.guard_firings.end());
  EXPECT_EQ(ov->second, 0);

  const Series s(out / "timeseries.csv");
  const std::size_t ct = s.col("time"), croll = s.col("Block.roll"), cz = s.col("Block.z"), cbl1 = s.col("BL1.grommet.tension");
  // Turned over by 180° ± 2° and set down on the trestles (1.5 m + half its 12 m height).
  const auto& last = s.rows.back();
  EXPECT_GT(std::abs(last[croll]), (180.0 - 2.0) * kPi / 180.0);
  EXPECT_NEAR(last[cz], 7.5, 0.05);
  // Fig. 21: while the block hangs still after the lift, each crane carries half of it
  // (symmetry in x), loaders 1, 2 (upper hook) and 3 (lower hook) of GC1 together. The split
  // between the upper and the lower lug is a quarter each by the lever rule, up to the roll
  // direction, which the lugs on the line through the centre of gravity leave to the ropes'
  // stretch (2 %); loaders 1 and 2 share the upper hook's quarter equally by symmetry (their
  // lugs are mirror images about the hook's plane; 0.5 %).
  const std::size_t cbl2 = s.col("BL2.grommet.tension"), cbl3 = s.col("BL3.grommet.tension");
  int checked = 0;
  for (const auto& row : s.rows)
    if (row[ct] > lifted + 10 && row[ct] < lifted + 29) {
      EXPECT_NEAR(row[cbl1] + row[cbl2] + row[cbl3], W / 2, 0.01 * W / 2) << "t = " << row[ct];
      EXPECT_NEAR(row[cbl1] + row[cbl2], W / 4, 0.02 * W / 4) << "t = " << row[ct];
      EXPECT_NEAR(row[cbl3], W / 4, 0.02 * W / 4) << "t = " << row[ct];
      EXPECT_NEAR(row[cbl1], row[cbl2], 0.005 * W / 8) << "t = " << row[ct];
      ++checked;
    }
  EXPECT_GE(checked, 10);
  // The two loaders of an upper hook share it equally whichever way up the block is: their
  // lugs lie on the axis it turns about. The hook's pitch swings the split between them, so
  // it is their means over the hanging phase, turnover included, that agree (1 %).
  double sum1 = 0, sum2 = 0;
  for (const auto& row : s.rows) {
    if (row[ct] <= lifted || row[ct] >= action(r, "S1").start) continue;
    sum1 += row[cbl1];
    sum2 += row[cbl2];
  }
  EXPECT_NEAR(sum1, sum2, 0.01 * sum1);
  // No lifting wire goes slack from lift-off to the set-down, except the lower hoists and
  // their loaders in the designed transfer about 90° (from the end of the first half to the
  // end of the lead-out).
  const double lifted_off = 20.0, landing = action(r, "S1").start + 250.0;
  for (const std::string crane : {"GC1", "GC2"})
    for (const std::string w : {".hoist_u1", ".hoist_u2", ".hoist_l1", ".hoist_l2"}) {
      const std::size_t c = s.col(crane + w + ".slack");
      const bool lower = w.find("_l") != std::string::npos;
      for (const auto& row : s.rows) {
        if (row[ct] < lifted_off || row[ct] > landing) continue;
        if (lower && row[ct] > half - 1 && row[ct] < led + 1) continue;
        EXPECT_EQ(row[c], 0.0) << crane + w << " slack at t = " << row[ct];
      }
    }

  // The lift plan's verdict passes: the hoists within their SWL, the grommets within MBL /
  // safety factor, the shares and the DAF as planned and the tilt within 3 deg outside the
  // turnover, the slings tight outside the designed transfer.
  EXPECT_EQ(r.verdict.status, "PASS");
  std::map<std::string, int> checks;
  for (const auto& c : r.verdict.checks) {
    ++checks[c.name];
    EXPECT_EQ(c.status, "PASS") << c.name << " " << c.subject << ": " << c.value << " against " << c.limit << " at t = "
                                << c.time_of_worst;
  }
  EXPECT_EQ(checks["dynamic hook load"], 8);
  EXPECT_EQ(checks["load share"], 8);
  EXPECT_EQ(checks["DAF"], 8);
  EXPECT_EQ(checks["sling load"], 6);
  EXPECT_EQ(checks["slack sling"], 6);
  EXPECT_EQ(checks["block tilt"], 1);
  // Planned shares from the rig's weights (the file's comments): hook 25 t, loaders 22 t.
  for (const auto& c : r.verdict.checks)
    if (c.name == "static hook load x DAF") {
      const bool upper = c.subject.find("hoist_u") != std::string::npos;
      EXPECT_NEAR(c.value, (upper ? 134.5e3 : 123.5e3) * kG * 1.15, 1e-6 * W) << c.subject;
    }
  // The turnover is what the window excuses: the block did turn through 90 deg in it.
  double max_tilt = 0;
  for (const auto& row : s.rows) max_tilt = std::max(max_tilt, std::min(std::abs(row[croll]), kPi - std::abs(row[croll])));
  EXPECT_GT(max_tilt, 80.0 * kPi / 180.0);
  for (const auto& c : r.verdict.checks)
    if (c.name == "block tilt") {
      EXPECT_LT(c.value, 3.0);
      EXPECT_NE(c.window.find("except during D1"), std::string::npos);
    }
}

}  // namespace
