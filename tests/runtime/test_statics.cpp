// The statics before the dynamics, through the runtime with the shipped plug-ins: a box on
// the ground by the contact module, Table 3 starting at rest from a rough guess, the wire
// that cannot reach, and `init { statics = off }`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scn_test/shipped.hpp"

using namespace scn;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.80665;

/// An example (empty text) or scenario text, checked clean.
struct Shipped : test::Shipped {
  dsl::LoadResult load(const std::string& name, const std::string& text) const {
    dsl::LoadResult r = text.empty() ? example(name) : dsl::load_text(name, text, options());
    EXPECT_EQ(r.diagnostics.error_count(), 0u) << name << "\n" << test::diagnostics(r);
    return r;
  }
};

const char* kBox = R"(
body Box {
  mass = 10 t
  shape = box(2 m, 3 m, 1 m)
}
force gravity G { }
force contact C { target = Box  with = ground  stiffness = 1e8 N/m  damping = 1e5 N.s/m }
init {
  Box.position = [0.3, -0.2, 0.9] m
  Box.rpy = [0.02, -0.03, 0.4] rad
}
)";

}  // namespace

// A 10 t box dropped from a rough pose onto the ground: at equilibrium its four bottom
// corners carry its weight, it sits level with its bottom face sunk m g / (4 k).
TEST(RuntimeStatics, BoxOnTheGroundCarriesItsWeightInTheContacts) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load("box.scn", kBox);
  runtime::Simulation sim = shipped.simulation(loaded);
  const runtime::StaticsReport& st = sim.statics();
  ASSERT_TRUE(st.solved);
  ASSERT_TRUE(st.result.converged) << st.result.message;
  ASSERT_EQ(st.contacts.size(), 1u);
  const double W = 10e3 * kG;
  EXPECT_NEAR(st.contacts[0].load / W, 1.0, 1e-9);
  RecordProperty("contact_load_error", ::testing::PrintToString(std::abs(st.contacts[0].load / W - 1.0)));
  mbd::World& w = sim.world();
  const mbd::BodyRef box = w.body("Box", "Box");
  EXPECT_NEAR(w.body_position(box).z(), 0.5 - W / (4 * 1e8), 1e-9);
  const mbd::Vec3 rpy = w.body_euler_angles(box);
  EXPECT_NEAR(rpy.x(), 0.0, 1e-9);
  EXPECT_NEAR(rpy.y(), 0.0, 1e-9);
  // Nothing holds it sideways or in yaw at rest (friction needs sliding): reported.
  EXPECT_EQ(st.result.unconstrained.size(), 3u);
}

// Table 3 from a rough guess of the block's position: the run starts at rest (the block does
// not move in the first second beyond what the slow joint drives give it) and W1 carries
// the block's weight at t = 0.
TEST(RuntimeStatics, TableThreeStartsAtRestWithTheBlockWeightOnW1) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load("two_link_arm.scn", "");
  runtime::Simulation sim = shipped.simulation(loaded);
  ASSERT_TRUE(sim.statics().result.converged) << sim.statics().result.message;
  runtime::RunOptions o;
  o.record_interval = 0.1;
  o.until = 1.0;
  const fs::path out = test::scratch("statics_table3");
  o.output_dir = out.string();
  const runtime::RunResult r = sim.run(o);
  ASSERT_TRUE(r.ok) << r.error;
  std::ifstream f(out / "timeseries.csv");
  std::string header, line;
  std::getline(f, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  auto col = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(std::atof(c.c_str()));
    rows.push_back(v);
  }
  ASSERT_GE(rows.size(), 10u);
  const double W = 50e3 * 9.81;  // the example's gravity is 9.81 m/s²
  EXPECT_NEAR(rows[0][static_cast<std::size_t>(col("W1.tension"))] / W, 1.0, 1e-6);
  RecordProperty("w1_tension_error", ::testing::PrintToString(std::abs(sim.statics().result.wires[0].tension / W - 1.0)));
  // The drives move the tip at most at rate·(|tip − J1| + |tip − J2|) with both joints at
  // 0.1 deg/min (J1 at (0, 0, 2) m, J2 20 m along Link1 at 70 deg, the tip 15 m further):
  // about 1.4e-3 m/s. A block let go 1 m off its equilibrium (the guess) would reach m/s.
  const double rate = 0.1 * M_PI / 180 / 60;
  const double a1 = 70 * M_PI / 180, a2 = a1 - 20 * M_PI / 180;
  const double tx = 20 * std::cos(a1) + 15 * std::cos(a2), tz = 20 * std::sin(a1) + 15 * std::sin(a2);
  const double bound = rate * (std::hypot(tx, tz) + 15.0);
  for (const char* c : {"Block.x", "Block.y", "Block.z"}) {
    const auto k = static_cast<std::size_t>(col(c));
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double speed = std::abs(rows[i][k] - rows[i - 1][k]) / (rows[i][0] - rows[i - 1][0]);
      EXPECT_LT(speed, bound) << c << " at t = " << rows[i][0];
    }
  }
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  ASSERT_TRUE(summary.contains("statics"));
  EXPECT_TRUE(summary["statics"]["converged"].get<bool>());
  EXPECT_NEAR(summary["statics"]["wires"][0]["tension"].get<double>() / W, 1.0, 1e-9);
  EXPECT_EQ(summary["statics"]["wires"][0]["name"], "W1");
  for (const char* k : {"residual", "iterations", "method", "contacts"}) EXPECT_TRUE(summary["statics"].contains(k)) << k;
  const auto timing = nlohmann::json::parse(std::ifstream(out / "timing.json"));
  EXPECT_GE(timing["statics_seconds"].get<double>(), 0.0);
}

// The hook 30 m up, the block lashed to the ground by 2 m: the 15 m wire cannot reach it.
// The simulation is not built (no dynamics from that state) and the message says why.
TEST(RuntimeStatics, WireTooShortStopsTheRunWithAClearMessage) {
  Shipped shipped;
  const std::string text = R"(
body Top { fixed = true  point hook = [0, 0, 30] m  point floor = [0, 0, 0] m }
body Block { mass = 50 t  shape = box(4 m, 4 m, 2 m)  point hook = [0, 0, 1] m  point foot = [0, 0, -1] m }
wire W1 { from = Top.hook  to = Block.hook  length = 15 m  EA = 500 MN }
wire Lashing { from = Top.floor  to = Block.foot  length = 2 m  EA = 500 MN }
force gravity G { }
init { Block.position = [0, 0, 10] m }
)";
  const dsl::LoadResult loaded = shipped.load("short.scn", text);
  try {
    runtime::Simulation sim = shipped.simulation(loaded);
    FAIL() << "statics balanced a block no wire can reach";
  } catch (const runtime::StaticsError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the wires W1, Lashing cannot reach them (too short by"), std::string::npos) << m;
    EXPECT_NE(m.find("the dynamics were not started"), std::string::npos) << m;
    EXPECT_FALSE(e.report().result.converged);
  }
  // With statics off the run starts from the given positions as they are.
  dsl::LoadResult off = shipped.load("short_off.scn", text + "init { statics = off }\n");
  EXPECT_FALSE(off.doc.model.init.statics);
  runtime::Simulation sim = shipped.simulation(off);
  EXPECT_FALSE(sim.statics().solved);
}

TEST(RuntimeStatics, StaticsTakesOnOrOff) {
  Shipped shipped;
  dsl::LoadOptions lo;
  lo.manifests = &shipped.manifests;
  const dsl::LoadResult r = dsl::load_text("bad.scn", std::string(kBox) + "init { statics = maybe }\n", lo);
  ASSERT_EQ(r.diagnostics.error_count(), 1u);
  EXPECT_NE(r.diagnostics.all()[0].message.find("statics takes on or off"), std::string::npos);
}

// A block that init does not place, hung on one wire: the statics start it under the hook at
// the wire's unstretched length and settle it at the hand-computed stretch δ = W L0 / EA.
TEST(RuntimeStatics, HungBlockWithoutAnInitPositionSettlesAtTheStretch) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load("hung.scn", R"(
gravity = [0, 0, -9.80665] m/s^2
body Top { fixed = true  point hook = [2, -1, 30] m }
body Block { mass = 50 t  shape = box(4 m, 4 m, 2 m)  point hook = [0, 0, 1] m }
wire W1 { from = Top.hook  to = Block.hook  length = 15 m  EA = 500 MN }
force gravity G { }
action Hold { start at 0 s  do normal  until elapsed 1 s }
)");
  runtime::Simulation sim = shipped.simulation(loaded);
  ASSERT_TRUE(sim.statics().result.converged) << sim.statics().result.message;
  const double W = 50e3 * kG, delta = W * 15 / 500e6;
  mbd::World& w = sim.world();
  const mbd::Vec3 p = w.body_position(w.body("Block", "Block"));
  EXPECT_NEAR(p.z(), 30 - 15 - delta - 1, 1e-9);
  EXPECT_NEAR(p.x(), 2, 1e-9);
  EXPECT_NEAR(p.y(), -1, 1e-9);
  EXPECT_NEAR(sim.statics().result.wires[0].tension / W, 1.0, 1e-9);
}

// A free-floating box barge in waves: the statics balance it in still water (the waves are
// left out: in them nothing would hold it against their surge force). 20 × 10 × 4 m of
// 410 t floats at draft m / (ρ L B) = 410 000 / (1025 · 20 · 10) = 2 m, its centre (the
// body origin) on the still-water level; surge, sway and yaw stay at the guess.
TEST(RuntimeStatics, FreeFloaterInWavesStartsFromTheStillWaterStatics) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load("floater.scn", R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = 20 ms }
sea { depth = 30 m  density = 1025 kg/m^3  waves = regular(height = 1 m, period = 6 s, heading = 20 deg) }
body Barge { mass = 410 t  shape = box(20 m, 10 m, 4 m) }
joint Float { kind = free  child = Barge }
force gravity G { }
force hydrostatic H { target = Barge  hull = box  size = [20, 10, 4] m  surface = incident  panel = 2 m }
init { Barge.position = [10, -5, 0.7] m  Barge.rpy = [0.01, 0.02, 0.3] rad }
action Ride { start at 0 s  do normal  until elapsed 2 s }
)");
  runtime::Simulation sim = shipped.simulation(loaded);
  const runtime::StaticsReport& st = sim.statics();
  ASSERT_TRUE(st.solved);
  ASSERT_TRUE(st.result.converged) << st.result.message;
  EXPECT_TRUE(st.still_water);
  mbd::World& w = sim.world();
  const mbd::BodyRef b = w.body("Barge", "Barge");
  EXPECT_NEAR(w.body_position(b).z(), 0.0, 1e-6);
  EXPECT_NEAR(w.body_position(b).x(), 10.0, 1e-9);
  EXPECT_NEAR(w.body_position(b).y(), -5.0, 1e-9);
  const mbd::Vec3 rpy = w.body_euler_angles(b);
  EXPECT_NEAR(rpy.x(), 0.0, 1e-6);
  EXPECT_NEAR(rpy.y(), 0.0, 1e-6);
  EXPECT_NEAR(rpy.z(), 0.3, 1e-3);  // levelling roll and pitch moves the z-y'-x'' yaw slightly
  EXPECT_EQ(st.result.unconstrained.size(), 3u);
  // The run then starts in the waves from there.
  runtime::RunOptions o;
  o.until = 1.0;
  const runtime::RunResult r = sim.run(o);
  EXPECT_TRUE(r.ok) << r.error;
}

// The shipped example: statics on again, balanced in still water.
TEST(RuntimeStatics, BargeInWavesExampleStartsFromStatics) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load("barge_in_waves.scn", "");
  EXPECT_TRUE(loaded.doc.model.init.statics);
  runtime::Simulation sim = shipped.simulation(loaded);
  ASSERT_TRUE(sim.statics().result.converged) << sim.statics().result.message;
  EXPECT_TRUE(sim.statics().still_water);
  mbd::World& w = sim.world();
  // Draft 9225 t / (1025 kg/m³ · 100 m · 30 m) = 3 m: the box centre on the still-water level.
  EXPECT_NEAR(w.body_position(w.body("Barge", "Barge")).z(), 0.0, 1e-6);
}
