// The paper's examples run end to end with the shipped plug-ins, asserted against the paper:
// section 5.1 (double compound pendulum) and Table 3 (two-link arm lifting a block).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scn/dsl/plan.hpp"
#include "scn_test/results.hpp"
#include "scn_test/shipped.hpp"

using namespace scn;
using test::action;
using test::Series;
using test::slurp;
using test::Shipped;
using test::source_dir;
namespace fs = std::filesystem;

namespace {

struct ExampleRun {
  dsl::LoadResult loaded;
  runtime::RunResult result;
  fs::path out;
};

// Loads an example with the settings' defaults from the plug-ins' manifests, as `scn run` does.
dsl::LoadResult load_example(const Shipped& shipped, const std::string& name) {
  dsl::LoadResult loaded = shipped.example(name);
  EXPECT_EQ(loaded.diagnostics.error_count(), 0u) << name << "\n" << test::diagnostics(loaded);
  return loaded;
}

ExampleRun run_example(const std::string& name, double record) {
  Shipped shipped;
  ExampleRun r;
  r.loaded = load_example(shipped, name);
  runtime::Simulation sim = shipped.simulation(r.loaded);
  runtime::RunOptions o;
  o.record_interval = record;
  r.out = test::scratch("example_" + name);
  o.output_dir = r.out.string();
  r.result = sim.run(o);
  return r;
}

}  // namespace

TEST(Examples, DoublePendulumSectionFiveOne) {
  const ExampleRun r = run_example("double_pendulum.scn", 0.05);
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const auto &a1 = action(r.result, "Actor1"), &a2 = action(r.result, "Actor2"), &a3 = action(r.result, "Actor3");
  // The paper: actor 2 ends first, then actor 1; actor 3 starts after both and turns joint 0
  // a further 90°. The motion drives turn the joints at exactly 3°/s: 30°, 45° and 135° are
  // reached at 10 s, 15 s and 45 s.
  EXPECT_LT(a2.end, a1.end);
  EXPECT_DOUBLE_EQ(a3.start, a1.end);
  EXPECT_NEAR(a2.end, 10.0, 1e-6);
  EXPECT_NEAR(a1.end, 15.0, 1e-6);
  EXPECT_NEAR(a3.end, 45.0, 1e-6);
  for (const auto& a : r.result.actions) EXPECT_EQ(a.outcome, scenario::ActionOutcome::kDone);
  // The end condition fires at the located crossing, not at the next 0.1 s poll: the last
  // sample before Actor1's end is still short of 45°, and the joint is at 45° when it ends.
  const Series s(r.out / "timeseries.csv");
  const std::size_t ct = s.col("time"), cq = s.col("Joint0.angle");
  ASSERT_LT(cq, s.names.size());
  double q_at_end = 0;
  for (const auto& row : s.rows) {
    if (row[ct] <= a1.end) q_at_end = row[cq];
  }
  EXPECT_LT(q_at_end, 45.0 * M_PI / 180.0 + 1e-6);
  EXPECT_GT(q_at_end, 45.0 * M_PI / 180.0 - 3.0 * M_PI / 180.0 * 0.05 - 1e-3);  // within one sample
}

TEST(Examples, TableThreeTwoLinkArm) {
  SCN_TEST_FULL_RUN();
  const ExampleRun r = run_example("two_link_arm.scn", 10.0);
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const double m = 60.0;
  const auto &a1 = action(r.result, "A1"), &a2 = action(r.result, "A2"), &a3 = action(r.result, "A3"),
             &a4 = action(r.result, "A4"), &a5 = action(r.result, "A5"), &a6 = action(r.result, "A6");
  for (const auto& a : r.result.actions) EXPECT_EQ(a.outcome, scenario::ActionOutcome::kDone) << a.id;
  // The kinematic timeline by hand (rates exact under motion drives): A1 5° at 0.1°/min,
  // A2 10°, A3 5 m at 0.1 m/min after both and 1 min, A4 and A5 5° after A3 and 1 min, A6
  // 10 m; and `scn plan`'s numbers (dsl::make_plan) are the same.
  const double by_hand[6][2] = {{0, 3000}, {0, 6000}, {6060, 9060}, {9120, 12120}, {9120, 12120}, {12180, 18180}};
  const runtime::ActionResult* all[6] = {&a1, &a2, &a3, &a4, &a5, &a6};
  Shipped shipped;
  const dsl::Plan plan = dsl::make_plan(r.loaded.doc, shipped.manifests);
  for (int k = 0; k < 6; ++k) {
    const dsl::PlannedAction* p = plan.find(all[k]->id);
    ASSERT_NE(p, nullptr) << all[k]->id;
    ASSERT_TRUE(p->start && p->end) << all[k]->id;
    EXPECT_NEAR(*p->start, by_hand[k][0], 1e-9) << all[k]->id;
    EXPECT_NEAR(*p->end, by_hand[k][1], 1e-9) << all[k]->id;
    EXPECT_NEAR(all[k]->start, *p->start, 1e-6) << all[k]->id;
    EXPECT_NEAR(all[k]->end, *p->end, 1e-6) << all[k]->id;
  }
  EXPECT_DOUBLE_EQ(a1.start, 0.0);
  EXPECT_DOUBLE_EQ(a2.start, 0.0);
  EXPECT_NEAR(a3.start, std::max(a1.end, a2.end) + m, 1e-6);  // A1 & A2, then 1 min
  EXPECT_NEAR(a4.start, a3.end + m, 1e-6);
  EXPECT_NEAR(a5.start, a3.end + m, 1e-6);
  EXPECT_NEAR(a6.start, std::max(a4.end, a5.end) + m, 1e-6);
  // W1 is the winch's length: 15 m → 10 m at 0.1 m/min takes 50 min; 10 m → 20 m, 100 min.
  EXPECT_NEAR(a3.end - a3.start, 50 * m, 1e-3);
  EXPECT_NEAR(a6.end - a6.start, 100 * m, 1e-3);

  // With the block at rest the tension in W1 equals its weight to 1 %: the minute after
  // hoisting (A3 done, the arm still) and at the very start.
  const Series s(r.out / "timeseries.csv");
  const std::size_t ct = s.col("time"), cT = s.col("W1.tension"), cL = s.col("W1.length");
  ASSERT_LT(cT, s.names.size());
  const double weight = 50e3 * 9.81;
  int checked = 0;
  for (const auto& row : s.rows) {
    const bool rest = row[ct] == 0.0 || (row[ct] > a3.end + 20 && row[ct] < a4.start - 10);
    if (!rest) continue;
    EXPECT_NEAR(row[cT], weight, 0.01 * weight) << "t = " << row[ct];
    ++checked;
  }
  EXPECT_GE(checked, 3);
  // W1 reached 10 m, then the block was lowered to 20 m.
  double min_len = 1e9, last_len = 0;
  for (const auto& row : s.rows) {
    min_len = std::min(min_len, row[cL]);
    last_len = row[cL];
  }
  EXPECT_NEAR(min_len, 10.0, 1e-6);
  EXPECT_NEAR(last_len, 20.0, 1e-6);
  ASSERT_EQ(r.result.wires.size(), 1u);
  EXPECT_LT(r.result.wires[0].max_tension, 1.1 * weight);  // a slow lift: no snatch load
}

// Reads J1's drive effort at t = 0 once both arm joints are driven (A1 and A2 begin in the
// same instant, in either order).
class EffortProbe final : public plugin::ActorBehaviour {
 public:
  EffortProbe(std::unique_ptr<plugin::ActorBehaviour> inner, mbd::World& w, plugin::Target t, double* out)
      : inner_(std::move(inner)), w_(w), t_(t), out_(out) {}

 private:
  void do_begin(plugin::ActorContext& c) override {
    inner_->begin(c);
    const mbd::Model& m = w_.model(t_.multibody);
    const int j1 = m.joint_index("J1"), j2 = m.joint_index("J2");
    if (!std::isnan(*out_) || !w_.is_prescribed(t_.multibody, j1) || !w_.is_prescribed(t_.multibody, j2)) return;
    Eigen::VectorXd x(w_.nx());
    x << w_.q(), w_.v();
    w_.update(c.time(), x);
    *out_ = w_.joint_effort(t_.multibody, j1);
  }
  void do_act(plugin::ActorContext& c, double dt) override { inner_->act(c, dt); }
  bool do_check(plugin::ActorContext& c) override { return inner_->check(c); }
  void do_end(plugin::ActorContext& c, bool i) override { inner_->end(c, i); }
  std::unique_ptr<plugin::ActorBehaviour> inner_;
  mbd::World& w_;
  plugin::Target t_;
  double* out_;
};

// J1's effort at t = 0 is the static moment about J1 of the two links and the hung block
// (J1 at 70°, J2 at −20°, so Link2 points at 50°), plus J1's damping × its rate.
TEST(Examples, TableThreeJ1EffortIsTheStaticMoment) {
  Shipped shipped;
  const dsl::LoadResult loaded = load_example(shipped, "two_link_arm.scn");
  double effort = std::nan("");
  runtime::Factories f = shipped.factories();
  auto inner = f.actor;
  f.actor = [&](const std::string& k, mbd::World& w, const plugin::Target& t, const plugin::Settings& s) {
    auto b = inner(k, w, t, s);
    if (k == "joint")
      return std::unique_ptr<plugin::ActorBehaviour>(std::make_unique<EffortProbe>(std::move(b), w, t, &effort));
    return b;
  };
  runtime::Simulation sim(runtime::compile(loaded.doc, &loaded.sources, shipped.manifests), f);
  runtime::RunOptions o;
  o.until = 1.0;
  o.output_dir = test::scratch("example_effort").string();
  ASSERT_TRUE(sim.run(o).ok);
  ASSERT_FALSE(std::isnan(effort));
  const double deg = M_PI / 180.0, g = 9.81;
  const double c1 = std::cos(70 * deg), c12 = std::cos(50 * deg);
  const double x_tip = 20 * c1 + 15 * c12;
  const double moment = g * (20e3 * 10 * c1 + 10e3 * (20 * c1 + 7.5 * c12) + 50e3 * x_tip);
  const double rate = 0.1 * deg / 60.0;     // both joints at 0.1°/min
  const double damping = 1e6 * rate;          // J1: 1 MN.m.s/rad × its rate
  // The block hangs at rest while the tip rises at ω1·x_tip + ω2·15 cos 50°: W1's damping
  // (20 kN.s/m) adds that stretch rate's force to the tension, at the lever arm x_tip.
  const double tip_rise = rate * x_tip + rate * 15 * c12;
  const double wire_damping = 20e3 * tip_rise * x_tip;
  EXPECT_NEAR(effort, moment + damping + wire_damping, 1e-6 * moment) << "moment " << moment;
}

// examples/sphere_heave_decay.scn does what its header says: the sphere starts 1 m above its
// equilibrium (the statics are off, or they would start it at rest), oscillates at the natural
// period it names (4.37 s) and its motion decays.
TEST(Examples, SphereHeaveDecayReleasesAndDecays) {
  const ExampleRun r = run_example("sphere_heave_decay.scn", 0.01);
  ASSERT_TRUE(r.result.ok) << r.result.error;
  const Series s(r.out / "timeseries.csv");
  const std::size_t ct = s.col("time"), cz = s.col("Sphere.z");
  ASSERT_LT(cz, s.names.size());
  ASSERT_GT(s.rows.size(), 100u);
  EXPECT_NEAR(s.rows.front()[cz], 1.0, 1e-9);
  std::vector<double> up;
  double early = 0.0, late = 0.0;
  for (std::size_t n = 1; n < s.rows.size(); ++n) {
    const double z0 = s.rows[n - 1][cz], z1 = s.rows[n][cz], t0 = s.rows[n - 1][ct], t1 = s.rows[n][ct];
    if (z0 < 0.0 && z1 >= 0.0) up.push_back(t0 + (t1 - t0) * z0 / (z0 - z1));
    if (t1 < 10.0) early = std::max(early, std::abs(z1));
    if (t1 >= 30.0) late = std::max(late, std::abs(z1));
  }
  ASSERT_GE(up.size(), 3u);
  EXPECT_NEAR((up[2] - up[0]) / 2.0, 4.37, 0.05);
  EXPECT_LT(late, 0.03 * early);  // 2 % left after 30 s (seven periods)
}

TEST(Examples, SameInputSameBytes) {
  const ExampleRun a = run_example("double_pendulum.scn", 0.1);
  const std::string first[3] = {slurp(a.out / "timeseries.csv"), slurp(a.out / "events.jsonl"),
                                slurp(a.out / "summary.json")};
  const ExampleRun b = run_example("double_pendulum.scn", 0.1);
  EXPECT_EQ(first[0], slurp(b.out / "timeseries.csv"));
  EXPECT_EQ(first[1], slurp(b.out / "events.jsonl"));
  EXPECT_EQ(first[2], slurp(b.out / "summary.json"));
  EXPECT_FALSE(first[1].empty());
}

TEST(Examples, ResetRunRepeatsTheFirst) {
  Shipped shipped;
  const dsl::LoadResult loaded = load_example(shipped, "double_pendulum.scn");
  runtime::Simulation sim = shipped.simulation(loaded);
  std::string first, replay;
  for (std::string* into : {&first, &replay}) {
    runtime::RunOptions o;
    const fs::path out = test::scratch("example_reset");
    o.output_dir = out.string();
    ASSERT_TRUE(sim.run(o).ok);
    *into = slurp(out / "timeseries.csv") + slurp(out / "events.jsonl") + slurp(out / "summary.json");
    sim.reset();
  }
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, replay);
}
