// The floating crane of the library (stdlib/cranes.scn) and section 5.3 of Ku & Ha (2016)
// (examples/floating_tandem_lift.scn) with the shipped plug-ins: the crane's statics against
// hand computations (draft, heel against ρ g ∇ GMt, the luffing rope against the moments about
// the luffing pin), and the tandem lift: lint and plan, lift-off, the barge moving clear, the
// three hooks' shares against the lever rule, the set-down, the verdict, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "scn/dsl/plan.hpp"
#include "scn_test/results.hpp"
#include "scn_test/shipped.hpp"

using namespace scn;
using test::action;
using test::Series;
using test::slurp;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;

int firings(const runtime::RunResult& r, const std::string& guard) {
  for (const auto& [g, n] : r.guard_firings)
    if (g == guard) return n;
  return -1;
}

// ---------------------------------------------------------------------------------------------
// The floating crane alone, in deep water, with a 500 t weight hung from the port deck edge
// amidships (y = B/2 = 24 m): the statics floats, heels and trims it and finds the boom angle
// from the luffing rope. Its defaults: hull 110 × 48 × 8 m, 20000 t, centre of mass 8 m aft
// and 1 m below the centre of the box (here), boom 1500 t on the pin 8 m aft of the bow and
// 3 m above the deck, hooks 60 t and 15 t hanging from the boom tip.
const char* kHeel = R"(
import std.cranes
gravity = [0, 0, -9.80665] m/s^2
sea { density = 1025 kg/m^3 }
instance FC = floating_crane(hull_com = [-8, 0, -1] m, draft = 4 m)
body Weight { mass = 500 t  shape = box(4 m, 4 m, 4 m)  point top = [0, 0, 2] m }
wire Side { from = FC.hull.deck_port  to = Weight.top  length = 10 m  EA = 2000 MN  type = wire  parts = 1 }
force gravity G { }
force hydrostatic H { target = FC.hull  hull = box  size = [110, 48, 8] m }
init { Weight.position = [0, 24, -8] m }
action Hold { start at 0 s  do normal  until elapsed 0.2 s }
stop when all done
)";

TEST(FloatingCraneStatics, DraftHeelAndLuffingRopeAgainstHandComputation) {
  test::Shipped shipped;
  const fs::path dir = test::scratch("tandem_heel");
  const dsl::LoadResult loaded = shipped.text(dir, "heel", kHeel);
  ASSERT_EQ(loaded.diagnostics.error_count(), 0u) << test::diagnostics(loaded);
  runtime::Simulation sim = shipped.simulation(loaded);
  ASSERT_TRUE(sim.statics().result.converged);
  runtime::RunOptions o;
  o.output_dir = (dir / "out").string();
  o.record_interval = 0.1;
  const runtime::RunResult r = sim.run(o);
  ASSERT_TRUE(r.ok) << r.error;
  const Series s(dir / "out" / "timeseries.csv");
  const auto& x = s.rows.front();  // t = 0: the equilibrium
  ASSERT_EQ(x[s.col("time")], 0.0);

  const double rho = 1025, L = 110, B = 48, D = 8;
  const double m_hull = 20000e3, m_boom = 1500e3, m_main = 60e3, m_aux = 15e3, w = 500e3;
  const double disp = m_hull + m_boom + m_main + m_aux + w;
  const double vol = disp / rho, T = vol / (L * B);
  // Draft: the box's centre sits D/2 − T above the water (trim and heel leave a box's
  // waterplane centroid at its centre).
  EXPECT_NEAR(x[s.col("FC.hull.z")], D / 2 - T, 0.01 * T);

  // Heights above the keel; the hung weights act at their suspension points.
  const double theta = x[s.col("FC.luffing.angle")];  // the boom's angle above the deck
  const double pin_z = D + 3, pin_x = L / 2 - 8;
  const double z_boom = pin_z + 55 * std::sin(theta);
  const double z_main = pin_z + 110 * std::sin(theta) - 3 * std::cos(theta);
  const double z_aux = pin_z + 114 * std::sin(theta) - 3 * std::cos(theta);
  const double KG = (m_hull * (D / 2 - 1) + m_boom * z_boom + m_main * z_main + m_aux * z_aux + w * D) / disp;
  const double KB = T / 2, BM = B * B / (12 * T), GMt = KB + BM - KG;
  ASSERT_GT(GMt, 0);
  // ρ g ∇ GMt · tan φ = w g · B/2 (small angle; the wall-sided correction is below 1e-4).
  const double heel = std::atan(w * kG * (B / 2) / (rho * kG * vol * GMt));
  // Roll about +x lifts the port side (+y): the weight there heels the hull the other way.
  const double roll = x[s.col("FC.hull.roll")];
  EXPECT_LT(roll, 0.0) << "heels to port, towards the weight";
  EXPECT_NEAR(-roll, heel, 0.05 * heel) << "GMt " << GMt << " m, heel " << heel * 180 / kPi << " deg";

  // The luffing rope holds the boom: its moment about the pin balances those of the boom's
  // weight and of the two hooks hung at the tip, with the boom's elevation in the world
  // (the angle above the deck plus the trim, bow up).
  const double elev = -x[s.col("FC.boom.pitch")];
  const double moment = kG * (m_boom * 55 * std::cos(elev) + m_main * (110 * std::cos(elev) + 3 * std::sin(elev)) +
                              m_aux * (114 * std::cos(elev) + 3 * std::sin(elev)));
  // The rope from the A-frame top (7, 0, D/2 + 50) to the boom head (100, 0, 3) in boom axes:
  // its lever about the pin, in the hull's plane.
  const double hx = pin_x + 100 * std::cos(theta) - 3 * std::sin(theta) - pin_x;
  const double hz = pin_z - D / 2 + 100 * std::sin(theta) + 3 * std::cos(theta) - (pin_z - D / 2);
  const double ax = 7 - pin_x, az = (D / 2 + 50) - (D / 2 + 3);
  const double ux = ax - hx, uz = az - hz, len = std::hypot(ux, uz);
  const double lever = std::abs(hx * uz - hz * ux) / len;
  const double rope = x[s.col("FC.luff_rope.tension")];
  EXPECT_NEAR(rope * lever, moment, 0.01 * moment);
  // The hoists carry their hooks, the side wire its weight.
  EXPECT_NEAR(x[s.col("FC.main_hoist.tension")], m_main * kG, 1e-3 * m_main * kG);
  EXPECT_NEAR(x[s.col("Side.tension")], w * kG, 1e-3 * w * kG);
}

// ---------------------------------------------------------------------------------------------
// Section 5.3.

TEST(TandemLift, LintsCleanAndPlansItsTimeline) {
  test::Shipped shipped;
  const dsl::LoadResult r = shipped.example("floating_tandem_lift.scn");
  EXPECT_EQ(r.diagnostics.error_count(), 0u) << test::diagnostics(r);
  EXPECT_EQ(r.diagnostics.warning_count(), 0u) << test::diagnostics(r);
  const dsl::Plan plan = dsl::make_plan(r.doc, shipped.manifests);
  std::map<std::string, const dsl::PlannedAction*> by_id;
  for (const auto& a : plan.actions) by_id[a.id] = &a;
  // The lift: 3 m at 1.5 m/min; the barge's tugs push for a set time; the goliaths travel
  // 65 m at 10 m/min after 30 s, as the tugs on the floating crane do.
  const double lift = 3.0 / 1.5 * 60;
  ASSERT_TRUE(by_id.at("U1")->duration);
  EXPECT_NEAR(*by_id.at("U1")->duration, lift, 1e-9);
  ASSERT_TRUE(by_id.at("Away")->start);
  ASSERT_TRUE(by_id.at("T1")->start && by_id.at("T1")->duration);
  EXPECT_NEAR(*by_id.at("T1")->start, *by_id.at("Away")->start + *by_id.at("Away")->duration + 30, 1e-9);
  EXPECT_NEAR(*by_id.at("T1")->duration, 65.0 / 10.0 * 60, 1e-9);
  ASSERT_TRUE(by_id.at("D1")->start);
  EXPECT_NEAR(*by_id.at("D1")->start, *by_id.at("T1")->start + *by_id.at("T1")->duration + 30, 1e-9);
}

// One run of the example, shared by the tests below.
struct TandemRun {
  test::Shipped shipped;
  fs::path out;
  runtime::RunResult result;
  bool statics_converged = false;
  double deck_load0 = -1;  // the barge deck's load at t = 0 (N)
};

TandemRun& tandem_run() {
  static std::unique_ptr<TandemRun> run = [] {
    auto r = std::make_unique<TandemRun>();
    const dsl::LoadResult loaded = r->shipped.example("floating_tandem_lift.scn");
    EXPECT_EQ(loaded.diagnostics.error_count(), 0u) << test::diagnostics(loaded);
    runtime::Simulation sim = r->shipped.simulation(loaded);
    r->statics_converged = sim.statics().result.converged;
    for (const auto& c : sim.statics().contacts)
      if (c.name == "Deck") r->deck_load0 = c.load;
    r->out = fs::temp_directory_path() / ("scn_tandem_run_" + std::to_string(::getpid()));
    fs::remove_all(r->out);
    runtime::RunOptions o;
    o.output_dir = r->out.string();
    o.record_interval = 1.0;
    r->result = sim.run(o);
    return r;
  }();
  return *run;
}

TEST(TandemLift, SectionFiveThree) {
  SCN_TEST_FULL_RUN();
  TandemRun& run = tandem_run();
  const runtime::RunResult& r = run.result;
  ASSERT_TRUE(run.statics_converged);
  ASSERT_TRUE(r.ok) << r.error;
  for (const auto& a : r.actions) EXPECT_EQ(a.outcome, scenario::ActionOutcome::kDone) << a.id;
  const double m_block = 3500e3, W = m_block * kG;
  // At t = 0 the cranes hold most of the weight; the barge's deck the rest.
  EXPECT_GT(run.deck_load0, 0.01 * W);
  EXPECT_LT(run.deck_load0, 0.10 * W);

  // Lift-off detected once, during the lift; no hook overloaded.
  EXPECT_EQ(firings(r, "LiftOff"), 1);
  EXPECT_EQ(firings(r, "Overload"), 0);
  const double lifted = action(r, "U1").end;
  EXPECT_GE(action(r, "Away").start, lifted + 30 - 1e-6);

  const Series s(run.out / "timeseries.csv");
  const std::size_t ct = s.col("time");
  const std::size_t cbx = s.col("B.hull.x"), cby = s.col("B.hull.y"), cbz = s.col("B.hull.z");
  const std::size_t cx = s.col("Block.x"), cy = s.col("Block.y"), cz = s.col("Block.z");
  // The floating crane's part of the block: its main hoist less its hook block (the two
  // grommets under the hook are inclined, their tensions add up to more than the load).
  const std::size_t cF = s.col("FC.main_hoist.tension");
  const double fc_hook = 60e3 * kG;
  const std::size_t cG1 = s.col("GC1_grommet.tension"), cG2 = s.col("GC2_grommet.tension");

  // The barge separates: from lift-off on, the block's bottom stays above the deck (the deck
  // 6.5 m / 2 above the barge's centre, the block's bottom 12 m below its centre), and the
  // barge ends clear of the block sideways (half its breadth and half the block's width).
  const double lift_off = lifted - 80;  // the hooks have risen 1 m: well after the touch is lost
  for (const auto& row : s.rows) {
    if (row[ct] < lift_off || row[ct] > action(r, "Away").end) continue;
    EXPECT_GT((row[cz] - 12.0) - (row[cbz] + 3.25), 0.5) << "t = " << row[ct];
  }
  const auto at = [&](double t) -> const std::vector<double>& {
    for (const auto& row : s.rows)
      if (row[ct] >= t) return row;
    return s.rows.back();
  };
  const auto& moved = at(action(r, "T1").start);
  EXPECT_GT(std::abs(moved[cby] - moved[cy]), 20.0 + 23.0);
  EXPECT_NEAR(moved[cbx], -47.0, 2.0);  // sideways, not along the dock

  // The shares of the three hooks by the lever rule (block axes, the centre of gravity at
  // (−4, 0)): the floating crane's grommets at x = −11, the goliaths' at −2 and 14, ±10 m
  // either side: 7 F = 20 (G1 + G2), G1 = G2, F + G1 + G2 = W. While the block hangs clear
  // (lift-off to the touch-down) each stays within 0.05 of it.
  const double F = 20.0 / 34.0, G = 7.0 / 34.0;
  const double hung_from = lifted - 60, hung_to = action(r, "D1").end - 5;
  int checked = 0;
  for (const auto& row : s.rows) {
    if (row[ct] < hung_from || row[ct] > hung_to) continue;
    const double f = row[cF] - fc_hook, g1 = row[cG1], g2 = row[cG2], sum = f + g1 + g2;
    EXPECT_NEAR(f / sum, F, 0.05) << "t = " << row[ct];
    EXPECT_NEAR(g1 / sum, G, 0.05) << "t = " << row[ct];
    EXPECT_NEAR(g2 / sum, G, 0.05) << "t = " << row[ct];
    ++checked;
  }
  EXPECT_GT(checked, 600);
  // And while it hangs still (before the barge moves), to 1 % of the weight: the wind across
  // the block changes the split by less.
  for (const auto& row : s.rows) {
    if (row[ct] < lifted + 5 || row[ct] > lifted + 25) continue;
    EXPECT_NEAR(row[cF] - fc_hook, F * W, 0.01 * W) << "t = " << row[ct];
    EXPECT_NEAR(row[cG1], G * W, 0.01 * W) << "t = " << row[ct];
    EXPECT_NEAR(row[cG2], G * W, 0.01 * W) << "t = " << row[ct];
  }

  // The braked trolleys stay where the statics left them (exactly: a held coordinate), so the
  // wind across the dock moves the block by the slings' swing only, under half a metre.
  const std::size_t ct1 = s.col("GC1.upper_traverse.position"), ct2 = s.col("GC2.upper_traverse.position");
  for (const auto& row : s.rows) {
    EXPECT_EQ(row[ct1], s.rows.front()[ct1]) << "t = " << row[ct];
    EXPECT_EQ(row[ct2], s.rows.front()[ct2]) << "t = " << row[ct];
    EXPECT_NEAR(row[cy], s.rows.front()[cy], 0.5) << "t = " << row[ct];
  }
  // The gantries travel on their drives, not against a brake: at the cruise speed the force
  // is the travel damping of the template (5 MN.s/m) times 10 m/min, 833 kN, plus what the
  // grommets pull along the dock (within 10 %).
  const std::size_t cf1 = s.col("GC1.travel.force"), cf2 = s.col("GC2.travel.force");
  const double cruise = 0.5 * (action(r, "T1").start + action(r, "T1").end), damping_force = 5e6 * 10.0 / 60.0;
  EXPECT_NEAR(at(cruise)[cf1], damping_force, 0.1 * damping_force);
  EXPECT_NEAR(at(cruise)[cf2], damping_force, 0.1 * damping_force);
  // The load stays clear of the boom over it (the declared clearance).
  const auto clear = std::find_if(r.verdict.checks.begin(), r.verdict.checks.end(),
                                  [](const auto& c) { return c.name == "clearance"; });
  ASSERT_NE(clear, r.verdict.checks.end());
  EXPECT_EQ(clear->subject, "Block - FC.boom");
  EXPECT_GT(clear->value, 3.0);

  // Carried 65 m into the dock and set down on the keel blocks (z = −8 m + 12 m).
  const auto& last = s.rows.back();
  EXPECT_NEAR(last[cx], -43.0 + 65.0, 1.0);
  EXPECT_NEAR(last[cz], -8.0 + 12.0, 0.05);
  EXPECT_LT(action(r, "Landed").end - action(r, "Landed").start, 59.0);  // by the load, not the timeout

  // The lift plan's verdict passes: hook loads, DAF, shares, tilt, slings.
  // No wire goes slack (the slings stay taut to the end); the one warning is the lift-off
  // guard's firing, which the verdict lists (status WARN, `scn run` exits 0).
  EXPECT_FALSE(r.verdict.failed());
  EXPECT_GE(r.verdict.checks.size(), 15u);
  for (const auto& c : r.verdict.checks) EXPECT_EQ(c.status, "PASS") << c.name << " " << c.subject;
  for (const auto& w : r.verdict.warnings)
    if (w.kind != "guard" || w.subject != "LiftOff") ADD_FAILURE() << w.kind << " " << w.subject << ": " << w.message;
}

TEST(TandemLift, SameBytesTwice) {
  SCN_TEST_FULL_RUN();
  TandemRun& first = tandem_run();
  ASSERT_TRUE(first.result.ok);
  test::Shipped shipped;
  const dsl::LoadResult loaded = shipped.example("floating_tandem_lift.scn");
  runtime::Simulation sim = shipped.simulation(loaded);
  const fs::path out = test::scratch("tandem_again");
  runtime::RunOptions o;
  o.output_dir = out.string();
  o.record_interval = 1.0;
  ASSERT_TRUE(sim.run(o).ok);
  for (const char* f : {"timeseries.csv", "events.jsonl", "summary.json"}) {
    const std::string a = slurp(first.out / f), b = slurp(out / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs between two runs";
  }
}

}  // namespace
