// Dry-run plans of the examples, checked against the timing rules (Table 3: `&` waits for the
// latest predecessor, plus the interval; duration = distance / rate), not against numbers
// copied from the output.
#include <gtest/gtest.h>

#include <algorithm>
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
  // After the guard: planned relative to its firing (at the earliest at its hold, 0 s).
  EXPECT_FALSE(p.find("C1")->start);
  EXPECT_EQ(p.find("C1")->anchor, "Slack.fired");
  EXPECT_DOUBLE_EQ(*p.find("C1")->start_after, 0);
  EXPECT_DOUBLE_EQ(*p.find("C1")->end_after, 1);
  EXPECT_EQ(p.find("C1")->note, "after Slack.fired (its time depends on state)");
}

// Past an action whose end depends on the state, the later ones are planned from that event:
// A1 hauls 2 m at 1 m/min (0 .. 120 s), A2 then until a tension (its end is the event
// A2.end, at the earliest 120 s), A3 10 s after it luffs 10 deg at 0.1 deg/s (100 s), A5
// waits for A3 and A1 (A1's 120 s comes before A2.end + 110 s) for 20 s. A4 pays W out from a
// length A2 left unknown: its duration is unknown too.
TEST(Plan, LaterActionsAreRelativeToAStateDependentEnd) {
  const LoadResult r = test::load(R"(
body B { fixed = true  point p = [0, 0, 20] m }
body C { mass = 1 t  shape = box(1 m, 1 m, 1 m)  point q = [0, 0, 0] m }
multibody arm {
  body Base { fixed = true }
  body L { mass = 1 t  shape = box(2 m, 1 m, 1 m)  com = [1, 0, 0] m }
  joint J1 { kind = revolute  parent = Base  child = L  axis = [0, -1, 0] }
}
wire W { from = B.p  to = C.q  length = 10 m  EA = 100 MN }
action A1 { start at 0 s  do wire W rate = -1 m/min  until W.length reaches 8 m }
action A2 { start after A1  do wire W rate = -0.1 m/min  until W.tension > 500 kN }
action A3 { start after A2  interval 10 s  do joint J1 rate = 0.1 deg/s  until J1.angle reaches 10 deg }
action A4 { start after A3  do wire W rate = 1 m/min  until W.length reaches 9 m }
action A5 { start after A3 & A1  do normal  until elapsed 20 s }
stop when all done
)");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  const Plan p = plan_of(r);
  const double a1 = 2.0 / (1.0 / 60), luff = 10.0 / 0.1;
  EXPECT_DOUBLE_EQ(*p.find("A1")->end, a1);
  const PlannedAction& A2 = *p.find("A2");
  EXPECT_DOUBLE_EQ(*A2.start, a1);
  EXPECT_FALSE(A2.end);
  EXPECT_EQ(A2.end_event, "A2.end");
  const PlannedAction& A3 = *p.find("A3");
  EXPECT_FALSE(A3.start);
  EXPECT_EQ(A3.anchor, "A2.end");
  EXPECT_DOUBLE_EQ(*A3.start_after, 10);
  EXPECT_NEAR(*A3.end_after, 10 + luff, 1e-9);
  EXPECT_NEAR(*A3.value_at_start, 0.0, 1e-12);  // J1 untouched before
  const PlannedAction& A4 = *p.find("A4");
  EXPECT_EQ(A4.anchor, "A2.end");
  EXPECT_NEAR(*A4.start_after, 10 + luff, 1e-9);
  EXPECT_FALSE(A4.value_at_start);  // A2 left W at a length the plan cannot know
  EXPECT_FALSE(A4.end_after);
  EXPECT_EQ(A4.end_event, "A4.end");
  const PlannedAction& A5 = *p.find("A5");
  EXPECT_EQ(A5.anchor, "A2.end");
  EXPECT_NEAR(*A5.start_after, 10 + luff, 1e-9);
  EXPECT_NEAR(*A5.end_after, 10 + luff + 20, 1e-9);
  EXPECT_EQ(A5.binding_predecessor, "A3");
  // The critical path runs through the event; the total is relative to it.
  EXPECT_EQ(p.critical_path, (std::vector<std::string>{"A1", "A2", "A3", "A5"}));
  EXPECT_EQ(p.total_after_event, "A2.end");
  EXPECT_NEAR(*p.total_after, 10 + luff + 20, 1e-9);
  ASSERT_EQ(p.events.size(), 1u);
  EXPECT_EQ(p.events[0].name, "A2.end");
  EXPECT_DOUBLE_EQ(p.events[0].earliest, a1);
  EXPECT_NEAR(*p.events[0].span, 10 + luff + 20, 1e-9);
  EXPECT_EQ(p.events[0].critical_path, (std::vector<std::string>{"A2", "A3", "A5"}));
  const std::string text = plan_text(p);
  EXPECT_NE(text.find("A2.end+10"), std::string::npos) << text;
  EXPECT_NE(text.find("after A2.end (its time depends on the state; at the earliest 120 s):"), std::string::npos) << text;
  EXPECT_NE(text.find("total duration: A2.end + 130 s"), std::string::npos) << text;
  EXPECT_NE(text.find("critical path: A1 -> A2 -> A3 -> A5"), std::string::npos) << text;
  const auto j = nlohmann::json::parse(plan_json(p));
  EXPECT_EQ(j["actions"][2]["anchor"], "A2.end");
  EXPECT_DOUBLE_EQ(j["actions"][2]["start_after_s"].get<double>(), 10);
  EXPECT_EQ(j["total_after"]["event"], "A2.end");
  EXPECT_EQ(j["events"][0]["event"], "A2.end");
  // `&` of the event and an absolute time after its earliest + offset cannot be placed.
  const LoadResult late = test::load(R"(
body B { fixed = true  point p = [0, 0, 20] m }
body C { mass = 1 t  shape = box(1 m, 1 m, 1 m)  point q = [0, 0, 0] m }
wire W { from = B.p  to = C.q  length = 10 m  EA = 100 MN }
action A1 { start at 0 s  do wire W rate = -0.1 m/min  until W.tension > 500 kN }
action A2 { start at 500 s  do normal  until elapsed 1 s }
action A3 { start after A1 & A2  do normal  until elapsed 1 s }
stop when all done
)");
  ASSERT_EQ(late.diagnostics.error_count(), 0u) << test::all_text(late);
  const Plan q = plan_of(late);
  EXPECT_TRUE(q.find("A3")->anchor.empty());
  EXPECT_FALSE(q.find("A3")->start);
  EXPECT_EQ(q.find("A3")->note, "start depends on state");
}

// The shipped examples: each planned time obeys end = start + duration, absolute or after
// its event, and every event a time is relative to is listed with its earliest time.
TEST(Plan, ShippedExamplesKeepTheirIdentitiesThroughEvents) {
  // (The marine examples need the marine plug-in's manifests, which these tests do not load.)
  for (const char* name : {"double_pendulum.scn", "two_link_arm.scn", "goliath_turnover.scn"}) {
    const LoadResult r = load_file(test::source_dir() + "/examples/" + name, test::options());
    ASSERT_EQ(r.diagnostics.error_count(), 0u) << name << test::all_text(r);
    const Plan p = plan_of(r);
    for (const PlannedAction& a : p.actions) {
      if (a.start && a.duration) {
        EXPECT_NEAR(*a.end, *a.start + *a.duration, 1e-9) << name << " " << a.id;
      }
      if (!a.anchor.empty()) {
        EXPECT_FALSE(a.start) << name << " " << a.id;
        ASSERT_TRUE(a.start_after) << name << " " << a.id;
        EXPECT_GE(*a.start_after, 0.0);
        if (a.duration) {
          EXPECT_NEAR(*a.end_after, *a.start_after + *a.duration, 1e-9) << name << " " << a.id;
        }
        EXPECT_TRUE(std::any_of(p.events.begin(), p.events.end(), [&](const PlanEvent& e) { return e.name == a.anchor; }))
            << name << " " << a.id;
      }
      // Nothing is left without a time that follows from an earlier one.
      if (a.can_start && !a.start && a.anchor.empty()) {
        EXPECT_EQ(a.note.rfind("start depends on state", 0), 0u) << name << " " << a.id << ": " << a.note;
      }
    }
    EXPECT_FALSE(p.critical_path.empty()) << name;
  }
}

// Five hoists that each stop on a tension, and a last action after all five: no end is known,
// not even after one event, so the total is a lower bound and says which ends are open.
TEST(Plan, EndsOnSeveralStatesMakeTheTotalALowerBound) {
  const LoadResult r = test::load(R"(
body B { fixed = true  point p = [0, 0, 20] m }
body C { mass = 1 t  shape = box(1 m, 1 m, 1 m)  point q = [0, 0, 0] m }
wire W1 { from = B.p  to = C.q  length = 10 m  EA = 100 MN }
wire W2 { from = B.p  to = C.q  length = 10 m  EA = 100 MN }
action D { start at 0 s  do wire W1 rate = 1 m/min  until W1.length reaches 12 m }
action P1 { start after D  do wire W1 rate = 1 m/min  until W1.tension < 1 kN }
action P2 { start after D  do wire W2 rate = 1 m/min  until W2.tension < 1 kN }
action Landed { start after P1 & P2  do normal  until elapsed 1 min }
action A { start after D  interval 10 s  do normal  until elapsed 5 s }
stop when all done
)");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  const Plan p = plan_of(r);
  EXPECT_DOUBLE_EQ(*p.total, 135.0);  // D 120 s, then A: 10 s + 5 s
  EXPECT_EQ(p.open_ended, (std::vector<std::string>{"P1", "P2", "Landed"}));
  const std::string text = plan_text(p);
  EXPECT_NE(text.find("total duration: 135 s"), std::string::npos) << text;
  EXPECT_NE(text.find("at least: the ends of P1, P2, Landed are not known before the run"), std::string::npos) << text;
  const auto j = nlohmann::json::parse(plan_json(p));
  EXPECT_EQ(j["open_ended"], nlohmann::json::array({"P1", "P2", "Landed"}));
  // One state end that later actions are planned after is not open: the total is relative.
  const LoadResult one = test::load(R"(
body B { fixed = true  point p = [0, 0, 20] m }
body C { mass = 1 t  shape = box(1 m, 1 m, 1 m)  point q = [0, 0, 0] m }
wire W1 { from = B.p  to = C.q  length = 10 m  EA = 100 MN }
action P1 { start at 0 s  do wire W1 rate = 1 m/min  until W1.tension < 1 kN }
action Landed { start after P1  do normal  until elapsed 1 min }
stop when all done
)");
  ASSERT_EQ(one.diagnostics.error_count(), 0u) << test::all_text(one);
  EXPECT_TRUE(plan_of(one).open_ended.empty());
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
