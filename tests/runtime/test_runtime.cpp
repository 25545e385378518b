// The runtime on the paper's examples, with small actor kinds defined here (the shipped
// plug-ins are tested on their own): compile, run, results, failures (byte-for-byte determinism: test_examples).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scn/dsl/frontend.hpp"
#include "scn/mbd/forces.hpp"
#include "scn/dsl/manifests.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/runtime/simulation.hpp"
#include "scn_test/results.hpp"
#include "scn_test/scratch.hpp"

#include <hdf5.h>

using namespace scn;
using test::action;
using test::slurp;
namespace fs = std::filesystem;

namespace {

// τ = kp (θ_ref(t) − θ) + kd (rate − θ̇), θ_ref = θ0 + rate (t − t0) while the action runs;
// holds θ_ref's last value afterwards.
class Drive final : public mbd::ForceElement {
 public:
  Drive(int mb, int joint, double kp, double kd) : ForceElement("drive"), mb_(mb), j_(joint), kp_(kp), kd_(kd) {}
  void start(double theta0, double t0, double rate) {
    theta0_ = theta0;
    t0_ = t0;
    rate_ = rate;
    active_ = true;
  }
  void hold(double t) {
    theta0_ = ref(t);
    t0_ = t;
    rate_ = 0.0;
  }
  bool active_ = false;

 private:
  double ref(double t) const { return theta0_ + rate_ * (t - t0_); }
  void do_apply(const mbd::World& w, double t, mbd::ForceAccumulator& acc) override {
    if (!active_) return;
    const double e = ref(t) - w.joint_position(mb_, j_);
    const double ed = rate_ - w.joint_velocity(mb_, j_);
    acc.add_joint_force(mb_, j_, 0, kp_ * e + kd_ * ed);
  }
  int mb_, j_;
  double kp_, kd_;
  double theta0_ = 0, t0_ = 0, rate_ = 0;
};

class JointActor final : public plugin::ActorBehaviour {
 public:
  JointActor(Drive& d, plugin::Target t, double rate) : drive_(d), target_(t), rate_(rate) {}

 private:
  void do_begin(plugin::ActorContext& c) override {
    drive_.start(c.world().joint_position(target_.multibody, target_.joint), c.time(), rate_);
    c.discontinuity();
  }
  void do_act(plugin::ActorContext&, double) override {}
  void do_end(plugin::ActorContext& c, bool) override { drive_.hold(c.time()); }
  Drive& drive_;
  plugin::Target target_;
  double rate_;
};

class WireActor final : public plugin::ActorBehaviour {
 public:
  WireActor(mbd::Wire* w, double rate) : wire_(w), rate_(rate) {}

 private:
  void do_begin(plugin::ActorContext& c) override { wire_->set_pay_rate(rate_, c.time()); }
  void do_act(plugin::ActorContext&, double) override {}
  void do_end(plugin::ActorContext& c, bool) override { wire_->set_pay_rate(0.0, c.time()); }
  mbd::Wire* wire_;
  double rate_;
};

class Nothing final : public plugin::ActorBehaviour {
  void do_act(plugin::ActorContext&, double) override {}
};

runtime::Factories test_factories() {
  auto drives = std::make_shared<std::map<std::pair<int, int>, Drive*>>();
  runtime::Factories f;
  f.actor = [drives](const std::string& kind, mbd::World& w, const plugin::Target& t,
                     const plugin::Settings& s) -> std::unique_ptr<plugin::ActorBehaviour> {
    if (kind == "joint") {
      auto key = std::make_pair(t.multibody, t.joint);
      if (!drives->count(key)) {
        // Gains from the joint's effective inertia M_jj: a 40 rad/s, critically damped loop,
        // which tracks a slow setpoint within a fraction of a degree under gravity.
        mbd::MatX M = mbd::MatX::Zero(w.nv(), w.nv());
        w.mass_matrix(w.q(), M);
        const double Mjj = M(w.v_offset(t.multibody) + w.model(t.multibody).idx_v(t.joint),
                             w.v_offset(t.multibody) + w.model(t.multibody).idx_v(t.joint));
        const double omega = 40.0;
        (*drives)[key] = &w.add_force(std::make_unique<Drive>(t.multibody, t.joint, Mjj * omega * omega, 2.0 * Mjj * omega));
      }
      return std::make_unique<JointActor>(*(*drives)[key], t, s.number("rate"));
    }
    if (kind == "wire") return std::make_unique<WireActor>(t.wire, s.number("rate"));
    if (kind == "normal") return std::make_unique<Nothing>();
    return nullptr;
  };
  f.force = [](const std::string& kind, const mbd::World&, const std::string& name, const plugin::Target&,
               const plugin::Settings& s, const plugin::Environment&) -> std::unique_ptr<mbd::ForceElement> {
    if (kind == "gravity") {
      const auto g = s.get("g").vector;
      return std::make_unique<mbd::Gravity>(mbd::Vec3(g[0], g[1], g[2]), name);
    }
    return nullptr;
  };
  return f;
}

using test::source_dir;

dsl::LoadResult load(const std::string& path, const dsl::LoadOptions& o = {}) {
  dsl::LoadOptions opt = o;
  opt.stdlib_dir = source_dir() + "/stdlib";
  auto r = dsl::load_file(path, opt);
  EXPECT_EQ(r.diagnostics.error_count(), 0u) << path;
  return r;
}

}  // namespace

TEST(Runtime, DoublePendulumActorsEndInThePapersOrder) {
  auto doc = load(source_dir() + "/examples/double_pendulum.scn");
  runtime::Simulation sim(runtime::compile(doc.doc, &doc.sources, dsl::builtin_manifests()), test_factories());
  runtime::RunOptions o;
  const fs::path out = test::scratch("dp");
  o.output_dir = out.string();
  const runtime::RunResult r = sim.run(o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.end_reason, "stop condition met");
  const auto& a1 = action(r, "Actor1");
  const auto& a2 = action(r, "Actor2");
  const auto& a3 = action(r, "Actor3");
  // 3 deg/s: kinematically 10 s, 15 s, then 30 s more. The drive lags its setpoint slightly.
  EXPECT_NEAR(a2.end, 10.0, 0.3);
  EXPECT_NEAR(a1.end, 15.0, 0.3);
  EXPECT_LT(a2.end, a1.end);
  EXPECT_DOUBLE_EQ(a3.start, a1.end);  // & of both: starts when the later ends
  EXPECT_NEAR(a3.end, 45.0, 0.6);
  for (const auto& a : r.actions) EXPECT_EQ(a.outcome, scenario::ActionOutcome::kDone);
  // The end condition fired at the located crossing: the angle equals the target there, and
  // the last row of the series is taken at that end time.
  auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["actions"].size(), 3u);
  std::istringstream csv(slurp(out / "timeseries.csv"));
  std::string header, line, last;
  std::getline(csv, header);
  while (std::getline(csv, line)) last = line;
  std::vector<std::string> names, cells;
  for (std::istringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  for (std::istringstream c(last); std::getline(c, line, ',');) cells.push_back(line);
  const auto col = std::find(names.begin(), names.end(), "Joint0.angle") - names.begin();
  ASSERT_LT(static_cast<std::size_t>(col), cells.size());
  EXPECT_NEAR(std::stod(cells[0]), a3.end, 1e-7);  // 9 significant digits in the CSV
  EXPECT_NEAR(std::stod(cells[static_cast<std::size_t>(col)]), 135.0 * M_PI / 180, 1e-6);
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json.tmp"));
}

TEST(Runtime, NumericalBlowUpNamesTheTimeAndLikelyCauseAndKeepsResults) {
  // A 1 t mass on a very stiff wire with a far too long explicit step.
  const std::string text = R"(
import std.units
integrator euler { step = 50 ms }
body Anchor { fixed = true
  point top = [0, 0, 10] m }
body Mass { mass = 1 t
  shape = box(1 m, 1 m, 1 m)
  point hook = [0, 0, 0.5] m }
wire W { from = Anchor.top  to = Mass.hook  length = 5 m  EA = 2000 MN  type = wire }
force gravity G { }
init { Mass.position = [0, 0, 4] m }
action Hold { start at 0 s  do normal  until elapsed 10 s }
)";
  const fs::path file = test::scratch("blowup_src") / "blowup.scn";
  { std::ofstream(file) << text; }
  auto doc = load(file.string());
  runtime::Simulation sim(runtime::compile(doc.doc, &doc.sources, dsl::builtin_manifests()), test_factories());
  runtime::RunOptions o;
  const fs::path out = test::scratch("blowup");
  o.output_dir = out.string();
  o.record_interval = 0.05;  // one sample per step: the series sees every step the summary does
  const runtime::RunResult r = sim.run(o);
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(r.diverged);
  EXPECT_NE(r.error.find("t = "), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("the run diverged"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("wire 'W'"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("reduce the step"), std::string::npos) << r.error;
  auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["end_reason"], "diverged");
  EXPECT_FALSE(summary["ok"].get<bool>());
  EXPECT_NEAR(summary["diverged"]["time"].get<double>() - summary["diverged"]["last_good"].get<double>(), 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(summary["end_time"].get<double>(), summary["diverged"]["last_good"].get<double>());
  // Long before NaN: the step that left the bounds is not in the results, and the summary's
  // extremum is the series' own (same steps, 9 significant digits in the CSV).
  std::istringstream csv(slurp(out / "timeseries.csv"));
  std::string header, line;
  std::getline(csv, header);
  std::vector<std::string> names;
  for (std::istringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  const auto col = static_cast<std::size_t>(std::find(names.begin(), names.end(), "W.tension") - names.begin());
  ASSERT_LT(col, names.size());
  double max_t = -1e300, t_of_max = 0, last_t = 0;
  while (std::getline(csv, line)) {
    std::vector<double> cells;
    for (std::istringstream c(line); std::getline(c, line, ',');) cells.push_back(std::atof(line.c_str()));  // actor phases read as 0
    ASSERT_TRUE(std::isfinite(cells[col]));
    if (cells[col] > max_t) max_t = cells[col], t_of_max = cells[0];
    last_t = cells[0];
  }
  EXPECT_NEAR(last_t, summary["end_time"].get<double>(), 1e-9);
  const double max_summary = summary["wires"][0]["max_tension"].get<double>();
  EXPECT_NEAR(max_summary, max_t, 1e-8 * std::abs(max_t));
  EXPECT_NEAR(summary["wires"][0]["time_of_max"].get<double>(), t_of_max, 1e-9);
  // Within the bound that stopped it: 100 x the weight of the 1 t mass.
  EXPECT_LE(max_summary, 100 * 1000 * 9.80665);
}

TEST(Runtime, LargeTimeSeriesAlsoGoesToHdf5) {
  auto doc = load(source_dir() + "/examples/double_pendulum.scn");
  runtime::Simulation sim(runtime::compile(doc.doc, &doc.sources, dsl::builtin_manifests()), test_factories());
  runtime::RunOptions o;
  o.record_interval = 0.01;
  o.hdf5_threshold = 10'000;  // this run records about 4500 rows of 24 values
  const fs::path out = test::scratch("h5");
  fs::remove_all(out);
  o.output_dir = out.string();
  ASSERT_TRUE(sim.run(o).ok);
  ASSERT_TRUE(fs::exists(out / "timeseries.h5"));
  EXPECT_FALSE(fs::exists(out / "timeseries.h5.tmp"));

  // The CSV's rows and columns.
  std::ifstream csv(out / "timeseries.csv");
  std::string header, line, last;
  std::getline(csv, header);
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  const std::size_t cols = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;

  const hid_t f = H5Fopen((out / "timeseries.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/timeseries", H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[0], rows);
  EXPECT_EQ(dims[1], cols);
  std::vector<double> v(dims[0] * dims[1]);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  EXPECT_EQ(v[0], 0.0);
  EXPECT_NEAR(v[(dims[0] - 1) * dims[1]], std::atof(last.c_str()), 1e-6);  // last time
  EXPECT_GT(H5Aexists(d, "columns"), 0);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}
