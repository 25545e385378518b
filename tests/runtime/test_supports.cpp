// The `support` module through the language and the runtime: an 800 t, 20 × 15 × 8 m block
// on four keel blocks — its weight shared by lever arms in the statics, lifted off by a wire
// (the `until Block.on_support == 0` event at the time the tension reaches the weight, by a
// hand computation), module observables (`S1.load`) in guards, and the run refusing a step
// the supports make unstable.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scn/dsl/frontend.hpp"
#include "scn/dsl/manifests.hpp"
#include "scn/plugin/export.hpp"
#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/runtime/simulation.hpp"
#include "scn_test/shipped.hpp"


using namespace scn;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.80665;

// The shipped plug-ins; scenario text checked to have `errors` errors.
struct Shipped : test::Shipped {
  dsl::LoadResult load(const std::string& name, const std::string& text, std::size_t errors = 0) const {
    dsl::LoadResult r = dsl::load_text(name, text, options());
    EXPECT_EQ(r.diagnostics.error_count(), errors) << name << (r.diagnostics.all().empty() ? "" : ": " + r.diagnostics.all()[0].message);
    return r;
  }
};

// Keel blocks 1.2 m high and 2 × 2 m at (±7, ±5) m; the centre of mass 1.5 m towards +x and
// 1 m towards −y of the box's centre. Sink ≈ m g / (k″ Σ A) = 2.5 mm.
std::string block_model(const std::string& step = "10 ms") {
  std::string s = R"(
gravity = [0, 0, -9.80665] m/s^2
integrator rk4 { step = )" + step + R"( }
body Crane { fixed = true  point sheave = [1.5, -1, 30] m }
body Block { mass = 800 t  shape = box(20 m, 15 m, 8 m)  com = [1.5, -1, 0] m  point lug = [1.5, -1, 4] m }
wire W1 { from = Crane.sheave  to = Block.lug  length = 20.9 m  EA = 2000 MN  damping = 20 kN.s/m }
force gravity G { }
)";
  const char* at[4] = {"[7, 5, 1.2]", "[-7, 5, 1.2]", "[-7, -5, 1.2]", "[7, -5, 1.2]"};
  for (int i = 0; i < 4; ++i)
    s += "force support S" + std::to_string(i + 1) + " { target = Block  with = ground  pad_centre = " + at[i] +
         " m  pad_length = 2 m  pad_width = 2 m  stiffness = 2e8 N/m^3  damping = 1.5e6 N.s/m^3  friction = 0.3 }\n";
  s += "init { Block.position = [0, 0, 5.25] m }\n";
  return s;
}

std::vector<std::vector<double>> read_csv(const fs::path& file, std::vector<std::string>& names) {
  std::ifstream f(file);
  std::string header, line;
  std::getline(f, header);
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(std::atof(c.c_str()));
    rows.push_back(v);
  }
  return rows;
}

}  // namespace

// Statics: the four keel blocks carry W/4 (1 + e_x x_i/a² + e_y y_i/b²), a = 7 m, b = 5 m,
// (e_x, e_y) ≈ (1.5, −1) m the centre of mass over the pads' centre (a rigid block on equal
// linear supports), in the statics report.
TEST(RuntimeSupports, StaticsSharesTheWeightByLeverArms) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load("keel.scn", block_model());
  runtime::Simulation sim = shipped.simulation(loaded);
  const runtime::StaticsReport& st = sim.statics();
  ASSERT_TRUE(st.result.converged) << st.result.message;
  ASSERT_EQ(st.contacts.size(), 4u);
  const double W = 800e3 * kG, a = 7, b = 5;
  // The centre of mass where the statics left it (it may shift a little while settling).
  const mbd::Vec3 G = sim.world().point_position(sim.world().body("Block", "Block"), mbd::Vec3(1.5, -1, 0));
  EXPECT_LT(std::hypot(G.x() - 1.5, G.y() + 1), 0.05);
  const double ex = G.x(), ey = G.y();
  const double x[4] = {a, -a, -a, a}, y[4] = {b, b, -b, -b};
  for (int i = 0; i < 4; ++i) {
    const double ip = 4.0 / 12 * (1 - 1.0 / 9);  // a pad's own second moment (2 m, 3 × 3 grid)
    const double ref = W / 4 * (1 + ex * x[i] / (a * a + ip) + ey * y[i] / (b * b + ip));
    EXPECT_EQ(st.contacts[static_cast<std::size_t>(i)].name, "S" + std::to_string(i + 1));
    EXPECT_NEAR(st.contacts[static_cast<std::size_t>(i)].load / ref, 1.0, 1e-6) << i;
    RecordProperty("S" + std::to_string(i + 1) + "_share_error",
                   ::testing::PrintToString(st.contacts[static_cast<std::size_t>(i)].load / ref - 1));
  }
}

// The wire is paid in at 1 cm/s from 10 cm slack. The supports let go when the tension
// reaches the weight with the block's bottom at the pads' top (z = 1.2 m): then the span is
// s* = 30 − 9.2 = 20.8 m and EA (s* − L)/L = W gives L* = s* / (1 + W/EA), at
// t* = (20.9 m − L*)/(1 cm/s). The action ends there on `Block.on_support == 0`.
TEST(RuntimeSupports, LiftOffIsAnEventWhenTheTensionReachesTheWeight) {
  Shipped shipped;
  const std::string text = block_model() + R"(
guard Light when S1.load < 100 kN
action A1 "Lift off" { start at 0 s  do wire W1 rate = -1 cm/s  until Block.on_support == 0 }
)";
  const dsl::LoadResult loaded = shipped.load("lift.scn", text);
  runtime::Simulation sim = shipped.simulation(loaded);
  runtime::RunOptions o;
  o.record_interval = 0.02;
  o.until = 30.0;
  const fs::path out = scn::test::scratch("support_lift");
  o.output_dir = out.string();
  const runtime::RunResult r = sim.run(o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.actions.size(), 1u);
  const double W = 800e3 * kG, EA = 2000e6, s_star = 30.0 - 9.2;
  const double t_star = (20.9 - s_star / (1 + W / EA)) / 0.01;
  const double t_event = r.actions[0].end;
  EXPECT_NEAR(t_event / t_star, 1.0, 0.01) << t_event << " vs " << t_star;
  RecordProperty("lift_off_time", ::testing::PrintToString(t_event));
  RecordProperty("lift_off_time_reference", ::testing::PrintToString(t_star));
  // The recorded tension reaches W within a few samples of the event.
  std::vector<std::string> names;
  const auto rows = read_csv(out / "timeseries.csv", names);
  const auto k = static_cast<std::size_t>(std::find(names.begin(), names.end(), "W1.tension") - names.begin());
  ASSERT_LT(k, names.size());
  double t_w = -1;
  for (std::size_t i = 1; i < rows.size() && t_w < 0; ++i)
    if (rows[i][k] >= W) t_w = rows[i - 1][0] + (W - rows[i - 1][k]) / (rows[i][k] - rows[i - 1][k]) * (rows[i][0] - rows[i - 1][0]);
  ASSERT_GT(t_w, 0.0);
  EXPECT_NEAR(t_event, t_w, 0.1);
  RecordProperty("tension_reaches_weight_time", ::testing::PrintToString(t_w));
  // The wire pulls along the centre of mass's vertical: every pad unloads in proportion, and
  // the guard on S1's own load fires once, before the lift-off.
  ASSERT_EQ(r.guard_firings.size(), 1u);
}

// Lint and run agree on the support observables: a module's own value, a body's, and
// an unknown one (with a suggestion).
TEST(RuntimeSupports, ObservablesAreCheckedByLint) {
  Shipped shipped;
  shipped.load("ok.scn", block_model() + "guard Off when Block.on_support == 0 and S2.in_contact == 0 and Block.load < 1 kN\n");
  const dsl::LoadResult bad = shipped.load("bad.scn", block_model() + "guard Off when S2.lod < 1 kN\n", 1);
  ASSERT_FALSE(bad.diagnostics.all().empty());
  EXPECT_NE(bad.diagnostics.all()[0].message.find("unknown observable 'lod' of force module 'S2'"), std::string::npos)
      << bad.diagnostics.all()[0].message;
  const dsl::LoadResult unit = shipped.load("unit.scn", block_model() + "guard Off when S2.load < 1 m\n", 1);
}

// The same keel blocks at a 50 ms step: the run refuses to start and says why (the friction
// on the 800 t block limits rk4 to about 11 ms).
TEST(RuntimeSupports, UnstableStepIsRefusedWithTheReason) {
  Shipped shipped;
  const dsl::LoadResult loaded = shipped.load("stiff.scn", block_model("50 ms"));
  try {
    runtime::Simulation sim = shipped.simulation(loaded);
    FAIL() << "a 50 ms rk4 step was accepted";
  } catch (const runtime::CompileError& e) {
    const std::string m = e.what();
    RecordProperty("message", m);
    EXPECT_NE(m.find("stiff.scn:"), std::string::npos) << m;
    EXPECT_NE(m.find("support modules on body 'Block' (S1, S2, S3, S4): rk4 at a step of 0.05 s"), std::string::npos) << m;
    EXPECT_NE(m.find("take a step of at most"), std::string::npos) << m;
  }
}
