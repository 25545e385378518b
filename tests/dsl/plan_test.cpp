// Dry-run plans of the examples, checked against the timing rules (Table 3: `&` waits for the
// latest predecessor, plus the interval; duration = distance / rate), not against numbers
// copied from the output.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "scn/dsl/plan.hpp"
#include "test_util.hpp"

namespace scn::dsl {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Plan plan_of(const LoadResult& r) { return make_plan(r.doc, builtin_manifests()); }

TEST(Plan, DoublePendulumActor2EndsFirstThen1Then3) {
  const LoadResult r = load_file(test::source_dir() + "/examples/double_pendulum.scn", test::options());
  ASSERT_EQ(r.diagnostics.all().size(), 0u) << test::all_text(r);
  const Plan p = plan_of(r);
  const auto* a1 = p.find("Actor1");
  const auto* a2 = p.find("Actor2");
  const auto* a3 = p.find("Actor3");
  ASSERT_TRUE(a1 && a2 && a3);
  ASSERT_TRUE(a1->end && a2->end && a3->end);
  EXPECT_LT(*a2->end, *a1->end);
  EXPECT_LT(*a1->end, *a3->end);
  // Same angular speed: durations proportional to the angles (45, 30, a further 90 deg).
  const double speed = r.doc.scenario.action("Actor1")->setting("rate")->value;
  EXPECT_DOUBLE_EQ(*a1->duration, 45 * kDeg / speed);
  EXPECT_DOUBLE_EQ(*a2->duration, 30 * kDeg / speed);
  EXPECT_DOUBLE_EQ(*a3->start, std::max(*a1->end, *a2->end));
  EXPECT_NEAR(*a3->duration, 90 * kDeg / speed, 1e-9);
  EXPECT_NEAR(*a3->value_at_start, 45 * kDeg, 1e-12);  // Joint 0 where Actor1 left it
  EXPECT_DOUBLE_EQ(*p.total, *a3->end);
  EXPECT_EQ(p.critical_path, (std::vector<std::string>{"Actor1", "Actor3"}));
}

TEST(Plan, TwoLinkArmFollowsTable3TimingRules) {
  const LoadResult r = load_file(test::source_dir() + "/examples/two_link_arm.scn", test::options());
  ASSERT_EQ(r.diagnostics.all().size(), 0u) << test::all_text(r);
  const Plan p = plan_of(r);
  const auto& sc = r.doc.scenario;
  auto at = [&](const char* id) { return *p.find(id); };
  auto duration = [&](const char* id, double from, double to) {
    return std::abs(to - from) / std::abs(sc.action(id)->setting("rate")->value);
  };
  const double minute = 60;
  // A1, A2: time triggers at 0 min.
  EXPECT_DOUBLE_EQ(*at("A1").start, 0);
  EXPECT_DOUBLE_EQ(*at("A2").start, 0);
  EXPECT_NEAR(*at("A1").duration, duration("A1", 70 * kDeg, 75 * kDeg), 1e-9);
  EXPECT_NEAR(*at("A2").duration, duration("A2", -20 * kDeg, -10 * kDeg), 1e-9);
  // A3: after A1 & A2, interval 1 min.
  EXPECT_NEAR(*at("A3").start, std::max(*at("A1").end, *at("A2").end) + minute, 1e-9);
  EXPECT_NEAR(*at("A3").duration, duration("A3", 15, 10), 1e-9);
  // A4, A5: after A3, interval 1 min, from the states A1 and A2 left.
  EXPECT_NEAR(*at("A4").start, *at("A3").end + minute, 1e-9);
  EXPECT_NEAR(*at("A5").start, *at("A3").end + minute, 1e-9);
  EXPECT_NEAR(*at("A4").value_at_start, 75 * kDeg, 1e-12);
  EXPECT_NEAR(*at("A5").value_at_start, -10 * kDeg, 1e-12);
  EXPECT_NEAR(*at("A4").duration, duration("A4", 75 * kDeg, 70 * kDeg), 1e-9);
  EXPECT_NEAR(*at("A5").duration, duration("A5", -10 * kDeg, -15 * kDeg), 1e-9);
  // A6: after A4 & A5, interval 1 min, lowers W1 from 10 m to 20 m.
  EXPECT_NEAR(*at("A6").start, std::max(*at("A4").end, *at("A5").end) + minute, 1e-9);
  EXPECT_NEAR(*at("A6").value_at_start, 10, 1e-12);
  EXPECT_NEAR(*at("A6").duration, duration("A6", 10, 20), 1e-9);
  EXPECT_NEAR(*p.total, *at("A6").end, 1e-9);
  // With the example's initial state: 303 min in all; A2 is the longer of A1 and A2.
  EXPECT_NEAR(*p.total, 303 * minute, 1e-6);
  EXPECT_EQ(p.critical_path, (std::vector<std::string>{"A2", "A3", "A4", "A6"}));
}

TEST(Plan, Table3VerbatimA6IsUnreachable) {
  // Table 3 gives A6 a pay-in rate (-0.1 m/min) with a 20 m target: from 10 m it never arrives.
  std::string text = read(test::source_dir() + "/examples/two_link_arm.scn");
  const std::string from = "do wire W1 rate = hoist_rate";
  const auto pos = text.find(from);
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, from.size(), "do wire W1 rate = -0.1 m/min");
  const LoadResult r = load_text(test::source_dir() + "/examples/two_link_arm.scn", text, test::options());
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.severity, Severity::error);
  EXPECT_EQ(d.code, "L06");
  EXPECT_EQ(d.message,
            "end condition of 'A6' cannot be reached: W1.length is 10 m when A6 starts and the rate -0.1 m/min moves it "
            "away from 20 m");
  const auto [line, col] = r.sources.line_col(d.loc);
  EXPECT_EQ(r.sources.line_text(d.loc), "  until W1.length reaches 20 m");
  EXPECT_EQ(col, 9);
  (void)line;
}

TEST(Plan, StateTriggersAndOrAlternatives) {
  const LoadResult r = test::load(R"(
body B { fixed = true  point p = [0, 0, 0] m }
body C { mass = 1 t  shape = box(1 m, 1 m, 1 m)  point q = [0, 0, 0] m }
wire W { from = B.p  to = C.q  length = 10 m  EA = 100 MN }
action A { start at 10 s  do wire W rate = -1 m/s  until W.length reaches 5 m }
action B1 { start after A | Slack  interval 2 s  do normal  until elapsed 3 s }
action C1 { start after Slack  do normal  until elapsed 1 s }
guard Slack when W.tension < 1 N
stop when all done
)");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  const Plan p = plan_of(r);
  EXPECT_DOUBLE_EQ(*p.find("A")->end, 15);
  // `|` takes the earliest known alternative; the guard's time is unknown.
  EXPECT_DOUBLE_EQ(*p.find("B1")->start, 17);
  EXPECT_DOUBLE_EQ(*p.find("B1")->end, 20);
  EXPECT_FALSE(p.find("C1")->start);
  EXPECT_EQ(p.find("C1")->note, "start depends on state");
}

TEST(Plan, JsonAndDotOutputs) {
  const LoadResult r = load_file(test::source_dir() + "/examples/two_link_arm.scn", test::options());
  const Plan p = plan_of(r);
  const auto j = nlohmann::json::parse(plan_json(p));
  ASSERT_EQ(j["actions"].size(), 6u);
  EXPECT_EQ(j["actions"][2]["id"], "A3");
  EXPECT_DOUBLE_EQ(j["actions"][2]["start_s"].get<double>(), *p.find("A3")->start);
  EXPECT_DOUBLE_EQ(j["total_s"].get<double>(), *p.total);
  EXPECT_EQ(j["critical_path"].size(), 4u);
  const std::string dot = plan_dot(r.doc, p);
  EXPECT_EQ(dot.rfind("digraph scenario {", 0), 0u);
  EXPECT_NE(dot.find("\"A3\" [shape=box"), std::string::npos);
  EXPECT_NE(dot.find("label=\"&\""), std::string::npos);
  // Deterministic output.
  EXPECT_EQ(plan_text(p), plan_text(plan_of(load_file(test::source_dir() + "/examples/two_link_arm.scn", test::options()))));
}

TEST(Plan, DiagnosticsJsonParses) {
  const LoadResult r = load_file(test::source_dir() + "/tests/dsl/lint/imports_broken.scn", test::options());
  const auto j = nlohmann::json::parse(format_json(r.sources, r.diagnostics.all()));
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["code"], "L08");
  EXPECT_EQ(j["diagnostics"][0]["line"], 2);
  EXPECT_EQ(j["diagnostics"][0]["column"], 21);
  EXPECT_EQ(j["diagnostics"][0]["imported_from"][0]["line"], 2);
  EXPECT_EQ(j["errors"], 1);
}

}  // namespace
}  // namespace scn::dsl
