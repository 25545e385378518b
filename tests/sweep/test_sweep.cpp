// The sweep library: grid and list values, Monte Carlo draws (moments against the
// distributions' closed forms, reproducibility), full factorial and paired expansion,
// dimension checks through the language front end, the sweep file.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "scn/dsl/frontend.hpp"
#include "sweep/sweep.hpp"
#include "sweep_test_util.hpp"

namespace scn::sweep {
namespace {

using test::unique_dir;
using test::write;

// Evaluates overrides with the real front end on the test scenario.
Evaluate evaluator(const std::string& scenario) {
  return [scenario](const Overrides& o, std::map<std::string, double>& si) {
    dsl::LoadOptions lo;
    lo.overrides = o;
    lo.run_checks = false;
    const dsl::LoadResult r = dsl::load_file(scenario, lo);
    std::string errors;
    for (const auto& d : r.diagnostics.all())
      if (d.severity == dsl::Severity::error) errors += d.message + ";";
    if (errors.empty())
      for (const auto& p : r.doc.parameters)
        if (p.overridden) si[p.name] = p.value;
    return errors;
  };
}

class SweepLib : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = unique_dir();
    scenario = dir + "/hoist.scn";
    write(scenario, test::hoist_scenario());
    evaluate = evaluator(scenario);
  }
  std::string dir, scenario;
  Evaluate evaluate;
};

struct Moments {
  double mean, variance;
};
Moments moments(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return {m, s / static_cast<double>(x.size() - 1)};
}

TEST_F(SweepLib, GridHasCountValuesFromFirstToLast) {
  const Axis a = parse_grid("hoist_rate=1:4:4m/min", "--grid");
  EXPECT_EQ(a.param, "hoist_rate");
  EXPECT_EQ(a.values, (std::vector<std::string>{"1 m/min", "2 m/min", "3 m/min", "4 m/min"}));
  EXPECT_EQ(parse_grid("x=0:1:3", "g").values, (std::vector<std::string>{"0", "0.5", "1"}));
  EXPECT_EQ(parse_grid("x = 2:5:1 t", "g").values, (std::vector<std::string>{"2 t"}));
  EXPECT_THROW(parse_grid("x=1:2", "g"), SweepError);
  EXPECT_THROW(parse_grid("x=1:2:0", "g"), SweepError);
  EXPECT_THROW(parse_grid("x=1:2:2.5", "g"), SweepError);
  EXPECT_THROW(parse_grid("=1:2:2", "g"), SweepError);
}

TEST_F(SweepLib, ListKeepsTheValueTexts) {
  EXPECT_EQ(parse_list("mass=700t, 800 t,900t", "l").values, (std::vector<std::string>{"700t", "800 t", "900t"}));
  EXPECT_THROW(parse_list("mass=700t,,900t", "l"), SweepError);
  EXPECT_THROW(parse_list("mass", "l"), SweepError);
}

TEST_F(SweepLib, NumberTextReadsBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, 812.345678901234, -2e-300, 1e300})
    EXPECT_EQ(std::stod(number_text(v)), v);
}

TEST_F(SweepLib, FullFactorialFirstAxisSlowest) {
  Definition def;
  def.axes.push_back(parse_grid("mass=40:60:3t", "--grid"));
  def.axes.push_back(parse_list("hoist_rate=1 m/min,2 m/min,3 m/min", "--list"));
  const auto cases = expand(def, evaluate);
  ASSERT_EQ(cases.size(), 9u);
  EXPECT_EQ(cases[0].id, "0001");
  EXPECT_EQ(cases[8].id, "0009");
  EXPECT_EQ(cases[1].params, (Overrides{{"mass", "40 t"}, {"hoist_rate", "2 m/min"}}));
  EXPECT_EQ(cases[3].params, (Overrides{{"mass", "50 t"}, {"hoist_rate", "1 m/min"}}));
  EXPECT_DOUBLE_EQ(cases[8].si.at("mass"), 60000.0);
  EXPECT_DOUBLE_EQ(cases[8].si.at("hoist_rate"), 3.0 / 60.0);
  std::set<Overrides> distinct;
  for (const auto& c : cases) distinct.insert(c.params);
  EXPECT_EQ(distinct.size(), 9u);
}

TEST_F(SweepLib, PairedZipsEqualLengths) {
  Definition def;
  def.paired = true;
  def.axes.push_back(parse_grid("mass=40:60:3t", "--grid"));
  def.axes.push_back(parse_list("hoist_rate=1 m/min,2 m/min,3 m/min", "--list"));
  const auto cases = expand(def, evaluate);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[2].params, (Overrides{{"mass", "60 t"}, {"hoist_rate", "3 m/min"}}));
  def.axes.push_back(parse_list("x=1,2", "--list"));
  EXPECT_THROW(expand(def, evaluate), SweepError);
}

TEST_F(SweepLib, DimensionErrorNamesParamAndExpectedDimension) {
  Definition def;
  def.axes.push_back(parse_grid("mass=40:60:3m", "--grid mass=40:60:3m"));
  try {
    expand(def, evaluate);
    FAIL() << "expected a dimension error";
  } catch (const SweepError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--grid mass=40:60:3m"), std::string::npos) << m;
    EXPECT_NE(m.find("mass needs mass (kg)"), std::string::npos) << m;
  }
  Definition undefined;
  undefined.axes.push_back(parse_list("mas=1 t", "--list mas=1 t"));
  EXPECT_THROW(expand(undefined, evaluate), SweepError);
  Definition twice;
  twice.axes.push_back(parse_list("mass=1 t", "a"));
  twice.axes.push_back(parse_list("mass=2 t", "b"));
  EXPECT_THROW(expand(twice, evaluate), SweepError);
  Definition nothing;
  EXPECT_THROW(expand(nothing, evaluate), SweepError);
}

// Sample moments against the distribution's within 4 standard errors:
// se(mean) = σ/√N; se(s²) = √((μ₄ − σ⁴)/N) with μ₄ = 3σ⁴ (normal), (b−a)⁴/80 (uniform).
TEST_F(SweepLib, NormalDrawsHaveTheDistributionsMoments) {
  const std::size_t n = 4000;
  const Distribution d = parse_mc("mass=normal(800 t, 20 t)", "--mc", "");
  const Draws dr = draw(d, 7, n, evaluate);
  ASSERT_EQ(dr.si.size(), n);
  const Moments m = moments(dr.si);
  const double mu = 800e3, sigma = 20e3, nn = static_cast<double>(n);
  EXPECT_NEAR(m.mean, mu, 4 * sigma / std::sqrt(nn));
  EXPECT_NEAR(m.variance, sigma * sigma, 4 * std::sqrt(2 * std::pow(sigma, 4) / nn));
  // Each text reads back (through the front end, as --set does) as its SI value.
  for (std::size_t k = 0; k < 5; ++k) {
    std::map<std::string, double> si;
    ASSERT_EQ(evaluate({{"mass", dr.texts[k]}}, si), "");
    EXPECT_NEAR(si["mass"], dr.si[k], 1e-9 * mu);
    EXPECT_NE(dr.texts[k].find(" t"), std::string::npos);
  }
}

TEST_F(SweepLib, UniformDrawsHaveTheDistributionsMoments) {
  const std::size_t n = 4000;
  const Draws dr = draw(parse_mc("mass=uniform(700 t, 900000 kg)", "--mc", ""), 11, n, evaluate);
  const Moments m = moments(dr.si);
  const double a = 700e3, b = 900e3, nn = static_cast<double>(n);
  const double var = (b - a) * (b - a) / 12, mu4 = std::pow(b - a, 4) / 80;
  EXPECT_NEAR(m.mean, (a + b) / 2, 4 * std::sqrt(var / nn));
  EXPECT_NEAR(m.variance, var, 4 * std::sqrt((mu4 - var * var) / nn));
  for (double x : dr.si) {
    EXPECT_GE(x, a);
    EXPECT_LT(x, b);
  }
}

TEST_F(SweepLib, TableDrawsFollowTheWeights) {
  write(dir + "/mass.csv", "# mass, weight\n1 t, 1\n2 t, 2\n3 t, 1\n4 t, 0\n");
  const std::size_t n = 4000;
  const Draws dr = draw(parse_mc("mass=table(mass.csv)", "--mc", dir), 3, n, evaluate);
  const Moments m = moments(dr.si);
  // Discrete: mean 2 t, variance 0.5 t², μ₄ = 0.5 t⁴.
  const double nn = static_cast<double>(n);
  EXPECT_NEAR(m.mean, 2000, 4 * std::sqrt(0.5e6 / nn));
  EXPECT_NEAR(m.variance, 0.5e6, 4 * std::sqrt((0.5e12 - 0.25e12) / nn));
  for (const auto& t : dr.texts) EXPECT_NE(t, "4 t");
  EXPECT_THROW(parse_mc("mass=table(missing.csv)", "--mc", dir), SweepError);
}

TEST_F(SweepLib, DrawsAreReproducibleFromTheSeed) {
  const Distribution d = parse_mc("mass=normal(800t,20t)", "--mc", "");
  EXPECT_EQ(draw(d, 7, 50, evaluate).texts, draw(d, 7, 50, evaluate).texts);
  EXPECT_NE(draw(d, 7, 50, evaluate).texts, draw(d, 8, 50, evaluate).texts);
  // Two parameters drawn together are independent streams: adding one leaves the other.
  Definition one, two;
  one.mc = {d};
  one.samples = 20;
  two.mc = {d, parse_mc("hoist_rate=uniform(1 m/min, 3 m/min)", "--mc", "")};
  two.samples = 20;
  const auto c1 = expand(one, evaluate), c2 = expand(two, evaluate);
  for (std::size_t k = 0; k < 20; ++k) EXPECT_EQ(c1[k].params[0], c2[k].params[0]);
}

TEST_F(SweepLib, McCombinesWithAGridAsOneAxis) {
  Definition def;
  def.axes.push_back(parse_grid("hoist_rate=1:2:2m/min", "--grid"));
  def.mc.push_back(parse_mc("mass=normal(50 t, 1 t)", "--mc", ""));
  def.samples = 3;
  EXPECT_EQ(expand(def, evaluate).size(), 6u);
  def.paired = true;
  EXPECT_THROW(expand(def, evaluate), SweepError);  // 2 against 3
  def.samples = 0;
  EXPECT_THROW(expand(def, evaluate), SweepError);
}

TEST_F(SweepLib, SweepFileGivesTheSameCasesAsOptions) {
  write(dir + "/cases.sweep",
        "# hoist plan\n"
        "grid mass = 40:60:3 t\n"
        "list hoist_rate = 1 m/min, 2 m/min   # three speeds\n"
        "set  other = 1\n");
  Definition from_file;
  read_sweep_file(dir + "/cases.sweep", from_file);
  EXPECT_EQ(from_file.fixed, (Overrides{{"other", "1"}}));
  from_file.fixed.clear();
  Definition from_options;
  from_options.axes.push_back(parse_grid("mass=40:60:3t", "--grid"));
  from_options.axes.push_back(parse_list("hoist_rate=1 m/min,2 m/min", "--list"));
  const auto a = expand(from_file, evaluate), b = expand(from_options, evaluate);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].params, b[k].params);

  write(dir + "/mc.sweep", "mc mass = normal(800 t, 20 t)\nsamples 5\nseed 9\npaired\n");
  Definition mc;
  read_sweep_file(dir + "/mc.sweep", mc);
  EXPECT_EQ(mc.samples, 5u);
  EXPECT_EQ(mc.seed, 9u);
  EXPECT_TRUE(mc.paired);

  write(dir + "/bad.sweep", "grid mass = 1:2:2 t\nvary mass = 3\n");
  Definition bad;
  try {
    read_sweep_file(dir + "/bad.sweep", bad);
    FAIL();
  } catch (const SweepError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.sweep:2: unknown keyword 'vary'"), std::string::npos) << e.what();
  }
}

// The aggregate reads summary.json fields by name and tolerates the forms the summary may take:
// max_tension as a number or {"value"}, a verdict string or object with a margin, max tilt.
TEST_F(SweepLib, AggregateReadsFiguresByName) {
  std::vector<Case> cases(4);
  const char* summaries[] = {
      R"({"end_reason": "stop condition met", "ok": true, "wires": [{"name": "W1", "max_tension": 2000.0},
          {"name": "W2", "max_tension": {"value": 3000.0, "time": 1.5}}], "verdict": {"result": "pass", "margin": 0.25},
          "max_tilt": 0.01})",
      R"({"end_reason": "stop condition met", "ok": true, "wires": [{"name": "W1", "max_tension": 5000.0}],
          "verdict": "fail", "bodies": [{"name": "B", "max_tilt": 0.2}, {"name": "C", "max_tilt": 0.3}]})",
      R"({"end_reason": "stop condition met", "ok": true, "wires": [{"name": "W1", "max_tension": 7000.0}],
          "verdict": {"status": "FAIL", "checks": [
            {"name": "dynamic hook load", "subject": "W1", "value": 7000.0, "limit": 6000.0, "unit": "N",
             "margin": -0.16666666666666666, "time_of_worst": 12.5, "status": "FAIL"},
            {"name": "load share", "subject": "W1", "value": 0.5, "limit": 0.55, "unit": "1",
             "margin": 0.0909, "time_of_worst": 3.0, "status": "PASS"},
            {"name": "block tilt", "subject": "B", "value": 4.0, "limit": 3.0, "unit": "deg",
             "margin": -0.3333333333333333, "time_of_worst": 20.0, "status": "FAIL", "window": "except during T1"}]}})",
      R"({"end_reason": "run failed", "ok": false, "error": "t = 1 s: NaN", "wires": []})"};
  const char* status[] = {"ok", "ok", "ok", "failed"};
  for (int k = 0; k < 4; ++k) {
    cases[k].id = "000" + std::to_string(k + 1);
    cases[k].params = {{"mass", std::to_string(k + 1) + " t"}};
    cases[k].si = {{"mass", 1000.0 * (k + 1)}};
    const std::string c = dir + "/agg/cases/" + cases[k].id;
    std::filesystem::create_directories(c);
    write(c + "/summary.json", summaries[k]);
    write(c + "/case.json", std::string(R"({"id": ")") + cases[k].id + R"(", "status": ")" + status[k] +
                                R"(", "exit_status": )" + (k == 3 ? "1" : k == 2 ? "3" : "0") + R"(, "reason": ")" +
                                (k == 3 ? "t = 1 s: NaN" : "") + "\"}");
  }
  cases.push_back({"0005", {{"mass", "5 t"}}, {{"mass", 5000.0}}});  // never ran
  const std::string text = write_aggregate(dir + "/agg", cases, {"mass"});
  const auto j = nlohmann::json::parse(test::read(dir + "/agg/sweep.json"));
  EXPECT_EQ(j["cases"][0]["max_tension"]["W2"], 3000.0);
  EXPECT_EQ(j["cases"][0]["max_tension_overall"], 3000.0);
  EXPECT_EQ(j["cases"][0]["verdict"], "pass");
  EXPECT_EQ(j["cases"][0]["margin"], 0.25);
  EXPECT_EQ(j["cases"][0]["max_tilt"], 0.01);
  EXPECT_EQ(j["cases"][0]["passed"], true);
  EXPECT_EQ(j["cases"][1]["verdict"], "fail");
  EXPECT_EQ(j["cases"][1]["max_tilt"], 0.3);
  EXPECT_EQ(j["cases"][1]["passed"], false);
  // The verdict's failing checks with their worst values, and the tightest check.
  const auto& f = j["cases"][2]["failing_checks"];
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0]["name"], "dynamic hook load");
  EXPECT_EQ(f[0]["subject"], "W1");
  EXPECT_EQ(f[0]["value"], 7000.0);
  EXPECT_EQ(f[0]["limit"], 6000.0);
  EXPECT_EQ(f[0]["time_of_worst"], 12.5);
  EXPECT_EQ(f[1]["name"], "block tilt");
  EXPECT_EQ(f[1]["window"], "except during T1");
  EXPECT_EQ(j["cases"][2]["worst_check"]["name"], "block tilt");
  EXPECT_EQ(j["cases"][2]["verdict"], "fail");
  EXPECT_TRUE(j["cases"][0]["failing_checks"].empty());
  EXPECT_TRUE(j["cases"][0]["worst_check"].is_null());
  EXPECT_EQ(j["cases"][3]["status"], "failed");
  EXPECT_EQ(j["cases"][3]["reason"], "t = 1 s: NaN");
  EXPECT_EQ(j["cases"][4]["status"], "incomplete");
  EXPECT_TRUE(j["cases"][4]["passed"].is_null());
  EXPECT_EQ(j["counts"]["passed"], 1);
  EXPECT_EQ(j["counts"]["verdict_fail"], 2);
  EXPECT_EQ(j["counts"]["incomplete"], 1);
  EXPECT_EQ(j["wires"], nlohmann::json::parse(R"(["W1", "W2"])"));
  EXPECT_NE(text.find("5 cases: 1 passed, 2 failed their verdict, 1 runs failed, 1 not complete"), std::string::npos) << text;
  EXPECT_NE(text.find("worst max tension: 7 kN in case 0003"), std::string::npos) << text;
  EXPECT_NE(text.find("case 0003 (mass = 3 t): verdict fail: dynamic hook load W1: 7000 N against 6000 N (margin -16.7 %) "
                      "at t = 12.5 s; block tilt B: 4 deg against 3 deg (margin -33.3 %) at t = 20 s\n"),
            std::string::npos) << text;
  EXPECT_NE(text.find("case 0002 (mass = 2 t): verdict fail\n"), std::string::npos) << text;
  EXPECT_NE(text.find("smallest verdict margin: -0.333"), std::string::npos) << text;
  EXPECT_NE(text.find(" in case 0003 (mass = 3 t)\n"), std::string::npos) << text;
  const std::string csv = test::read(dir + "/agg/sweep.csv");
  EXPECT_NE(csv.find("id,mass,mass [SI],status,exit_status,end_reason,verdict,margin,max_tilt,max_tension W1 [N],"
                      "max_tension W2 [N],failing_checks,worst_check,reason\n"),
            std::string::npos) << csv;
  EXPECT_NE(csv.find("0002,2 t,2000,ok,0,stop condition met,fail,,0.3,5000,,,,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",dynamic hook load W1: 7000 N against 6000 N (margin -16.7 %) at t = 12.5 s; block tilt B: 4 deg "
                      "against 3 deg (margin -33.3 %) at t = 20 s,block tilt B: 4 deg against 3 deg (margin -33.3 %) at t = 20 s,"),
            std::string::npos) << csv;
}

}  // namespace
}  // namespace scn::sweep
