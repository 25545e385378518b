// The language: IR values in SI, templates, imports, parameters with --set, number lexing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scn/dsl/units.hpp"
#include "test_util.hpp"

namespace scn::dsl {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const char* const kModel = R"(
body Base { fixed = true  point top = [0, 0, 10] m }
body Arm { mass = 2 t  shape = box(10 m, 1 m, 1 m)  point tip = [10, 0, 0] m }
joint J1 { kind = revolute  parent = Base  child = Arm  axis = [0, 0, 2]  limits = [-10 deg, 90 deg]
           damping = 1 kN.m.s/rad }
joint S1 { kind = prismatic  parent = Base  child = Arm  axis = [1, 0, 0]  limits = [0 m, 5 m] }
wire W1 { from = Base.top  to = Arm.tip  length = 15 m  EA = 500 MN  damping = 2 kN.s/m  parts = 4 }
)";

TEST(Language, ModelIsResolvedToSI) {
  const LoadResult r = test::load(std::string(kModel) + "init { J1.angle = 30 deg  J1.rate = 6 deg/min  W1.length = 12 m }");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  const Model& m = r.doc.model;
  const Body* arm = m.body("Arm");
  ASSERT_NE(arm, nullptr);
  EXPECT_DOUBLE_EQ(arm->mass, 2000);
  // Box inertia from the shape: m/12 (b^2 + c^2).
  EXPECT_DOUBLE_EQ(arm->inertia.ixx, 2000.0 / 12 * 2);
  EXPECT_DOUBLE_EQ(arm->inertia.izz, 2000.0 / 12 * 101);
  const Joint* j = m.joint("J1");
  ASSERT_NE(j, nullptr);
  EXPECT_DOUBLE_EQ(*j->lower, -10 * kDeg);
  EXPECT_DOUBLE_EQ(*j->upper, 90 * kDeg);
  EXPECT_DOUBLE_EQ(j->damping, 1000);
  EXPECT_DOUBLE_EQ(j->axis[2], 1.0);  // normalised
  EXPECT_EQ(m.joint("S1")->kind, JointKind::prismatic);
  EXPECT_DOUBLE_EQ(*m.joint("S1")->upper, 5.0);
  const Wire* w = m.wire("W1");
  ASSERT_NE(w, nullptr);
  EXPECT_DOUBLE_EQ(w->ea, 500e6);
  EXPECT_DOUBLE_EQ(w->length0, 12);  // from init
  EXPECT_EQ(w->parts, 4);
  EXPECT_EQ(w->to_body, "Arm");
  EXPECT_EQ(w->to_point, "tip");
  ASSERT_EQ(m.init.joints.size(), 1u);
  EXPECT_DOUBLE_EQ(*m.init.joints[0].position, 30 * kDeg);
  EXPECT_DOUBLE_EQ(*m.init.joints[0].velocity, 6 * kDeg / 60);
}

TEST(Language, ScenarioIsResolvedToSI) {
  const LoadResult r = test::load(std::string(kModel) + R"(
param SWL = 50 tf
action A1 "Luff" { start at 2 min  interval 30 s  do joint J1 rate = 0.1 deg/min  until J1.angle reaches 75 deg }
action A2 { start after A1 & (A3 | Overload)  do wire W1 rate = -0.1 m/min, type = spring
            until W1.length reaches 10 m or W1.tension > 0.9 * SWL }
action A3 { start at 0 s  do normal  until elapsed 5 min }
guard Overload when W1.tension > SWL hold 2 s interrupt A2
stop when all done or time > 48 h
)");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  const Scenario& s = r.doc.scenario;
  const Action* a1 = s.action("A1");
  ASSERT_NE(a1, nullptr);
  EXPECT_EQ(a1->title, "Luff");
  EXPECT_EQ(a1->trigger.kind, Trigger::Kind::time);
  EXPECT_DOUBLE_EQ(a1->trigger.time, 120);
  EXPECT_DOUBLE_EQ(a1->interval, 30);
  EXPECT_EQ(a1->target_kind, TargetKind::joint);
  EXPECT_DOUBLE_EQ(a1->setting("rate")->value, 0.1 * kDeg / 60);
  ASSERT_TRUE(a1->until);
  EXPECT_EQ(a1->until->op, Expr::Op::reaches);
  EXPECT_DOUBLE_EQ(a1->until->args[1].value, 75 * kDeg);
  const Action* a2 = s.action("A2");
  ASSERT_EQ(a2->trigger.kind, Trigger::Kind::all);
  ASSERT_EQ(a2->trigger.args.size(), 2u);
  EXPECT_EQ(a2->trigger.args[1].kind, Trigger::Kind::any);
  EXPECT_EQ(a2->trigger.args[1].args[1].kind, Trigger::Kind::guard);
  EXPECT_EQ(a2->setting("type")->symbol, "spring");
  // 0.9 * SWL folded into one constant force.
  const Expr& rel = a2->until->args[1];
  EXPECT_EQ(rel.op, Expr::Op::gt);
  EXPECT_EQ(rel.args[1].op, Expr::Op::constant);
  EXPECT_NEAR(rel.args[1].value, 0.9 * 50 * 9806.65, 1e-6);
  EXPECT_EQ(rel.args[1].dim, plugin::dim::force);
  ASSERT_EQ(s.guards.size(), 1u);
  EXPECT_DOUBLE_EQ(s.guards[0].hold, 2);
  EXPECT_EQ(s.guards[0].interrupts, std::vector<std::string>{"A2"});
  ASSERT_TRUE(s.stop);
  EXPECT_EQ(s.stop->op, Expr::Op::or_);
}

TEST(Language, BodyActorAndForceModulesFollowTheirManifests) {
  const LoadResult r = test::load(std::string(kModel) + R"(
force damper D1 { target = Arm  linear = 10 kN.s/m }
force contact C1 { target = Arm  with = Base  stiffness = 1e8 N/m  friction = 0.2 }
force gravty G { }
force damper D2 { target = Arm  linear = -1 N.s/m }
force contact C2 { target = Arm  stiffness = 1 N }
action Push { start at 0 s  do body Arm force = [10, 0, 0] kN, module = D1  until elapsed 30 s }
action Kick { start at 0 s  do body Arm force = 10 kN  until elapsed 1 s }
stop when all done
)");
  std::vector<std::pair<std::string, std::string>> got;
  for (const auto& d : r.diagnostics.all()) got.emplace_back(d.code, d.message);
  const std::vector<std::pair<std::string, std::string>> want = {
      {"L02", "unknown force module 'gravty'"},
      {"L07", "'linear' = -1 is outside its range [0, inf] (SI)"},
      {"L04", "force module 'contact' needs setting 'with'"},
      {"L08", "dimension mismatch: 'stiffness' needs stiffness (N/m), got force (N)"},
      {"L08", "'force' needs a vector of 3 values of force (N)"},
  };
  EXPECT_EQ(got, want) << test::all_text(r);
  const Action* push = r.doc.scenario.action("Push");
  ASSERT_NE(push, nullptr);
  EXPECT_EQ(push->target_kind, TargetKind::body);
  EXPECT_DOUBLE_EQ(push->setting("force")->vector[0], 10e3);
  EXPECT_EQ(push->setting("module")->symbol, "D1");
  ASSERT_EQ(r.doc.model.forces.size(), 4u);
  EXPECT_EQ(r.doc.model.forces[1].kind, "contact");
  EXPECT_EQ(r.doc.model.forces[1].settings.size(), 3u);
}

TEST(Language, PrismaticJointRateIsALengthRate) {
  const LoadResult ok = test::load(std::string(kModel) +
                                   "action A { start at 0 s  do joint S1 rate = 1 m/min  until S1.position reaches 2 m }\n"
                                   "stop when all done");
  EXPECT_EQ(ok.diagnostics.error_count(), 0u) << test::all_text(ok);
  const LoadResult bad = test::load(std::string(kModel) +
                                    "action A { start at 0 s  do joint S1 rate = 1 deg/min  until S1.position reaches 2 m }\n"
                                    "stop when all done");
  ASSERT_EQ(bad.diagnostics.error_count(), 1u) << test::all_text(bad);
  EXPECT_EQ(bad.diagnostics.all()[0].message,
            "dimension mismatch: 'rate' needs velocity (m/s), got angular velocity (rad/s)");
}

TEST(Language, TemplatesAreInstantiatedUnderTheirNames) {
  const LoadResult r = test::load(R"(
import std.cranes
instance GC1 = goliath(span = 120 m, hook_mass = 18 t)
instance GC2 = goliath(span = 80 m, height = 60 m)
action Hoist { start at 0 s  do wire GC1.hoist_u1 rate = -1 m/min  until GC1.hoist_u1.length reaches 20 m }
action Move { start after Hoist  do joint GC2.upper_traverse rate = 2 m/min
              until GC2.upper_traverse.position reaches 10 m }
stop when all done
)");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  const Model& m = r.doc.model;
  ASSERT_NE(m.body("GC1.girder"), nullptr);
  ASSERT_NE(m.body("GC2.girder"), nullptr);
  EXPECT_DOUBLE_EQ(m.body("GC1.girder")->shape.size[1], 120);
  EXPECT_DOUBLE_EQ(m.body("GC2.girder")->shape.size[1], 80);
  EXPECT_DOUBLE_EQ(m.body("GC1.girder")->com[2], 80 - 5);  // default height, half the girder's depth below
  EXPECT_DOUBLE_EQ(m.body("GC2.girder")->com[2], 60 - 5);
  EXPECT_DOUBLE_EQ(m.body("GC1.hook_u")->mass, 18e3);
  EXPECT_DOUBLE_EQ(*m.joint("GC1.upper_traverse")->upper, 0.45 * 120);
  EXPECT_EQ(m.joint("GC1.upper_traverse")->parent, "GC1.girder");
  EXPECT_EQ(m.wire("GC2.hoist_u1")->from_body, "GC2.upper_trolley");
  EXPECT_EQ(m.wire("GC2.hoist_l2")->from_body, "GC2.lower_trolley");
  EXPECT_EQ(m.multibodies.size(), 2u);
  EXPECT_EQ(r.doc.scenario.action("Move")->target_kind, TargetKind::joint);
}

TEST(Language, TemplateParameterLeftAtNoneDropsItsProperty) {
  // The goliath's hoists have no planned share unless the instance gives one: the verdict then
  // splits the load equally over the hoists without one (a one-crane lift: a quarter each).
  const LoadResult r = test::load(R"(
import std.cranes
instance GC1 = goliath()
instance GC2 = goliath(share_u = 0.3)
template probe(m = none) { body B { mass = m  shape = box(1 m, 1 m, 1 m) } }
instance P = probe()
)");
  ASSERT_EQ(r.diagnostics.error_count(), 1u) << test::all_text(r);
  EXPECT_EQ(r.diagnostics.all()[0].code, "L04") << test::all_text(r);  // P.B without its mass
  auto share = [&](const std::string& wire) -> std::optional<double> {
    for (const Capacities& c : r.doc.model.capacities)
      if (c.entity == wire)
        for (const Setting& s : c.settings)
          if (s.name == "share") return s.value;
    return std::nullopt;
  };
  auto swl = [&](const std::string& wire) {
    for (const Capacities& c : r.doc.model.capacities)
      if (c.entity == wire)
        for (const Setting& s : c.settings)
          if (s.name == "SWL") return true;
    return false;
  };
  EXPECT_TRUE(swl("GC1.hoist_u1"));
  EXPECT_FALSE(share("GC1.hoist_u1").has_value());
  EXPECT_FALSE(share("GC1.hoist_l2").has_value());
  ASSERT_TRUE(share("GC2.hoist_u2").has_value());
  EXPECT_DOUBLE_EQ(*share("GC2.hoist_u2"), 0.3);
  EXPECT_FALSE(share("GC2.hoist_l1").has_value());
}

TEST(Language, TemplateArgumentsAreChecked) {
  const LoadResult r = test::load("import std.cranes\ninstance GC1 = goliath(span = 120 t, hieght = 9 m)\n");
  ASSERT_EQ(r.diagnostics.error_count(), 2u) << test::all_text(r);
  EXPECT_EQ(r.diagnostics.all()[0].message, "dimension mismatch: parameter 'span' needs length (m), got mass (kg)");
  EXPECT_EQ(r.diagnostics.all()[1].message, "template 'goliath' has no parameter 'hieght'");
  EXPECT_EQ(r.diagnostics.all()[1].hint, "did you mean 'height'?");
}

TEST(Language, RelativeImportsAndStdlibUnits) {
  const LoadResult r = test::load("import std.units\nimport \"lib/broken_lib.scn\"\nparam reach = 10 ft\n");
  // broken_lib.scn has one error; std.units adds ft.
  EXPECT_EQ(r.diagnostics.error_count(), 1u) << test::all_text(r);
  ASSERT_EQ(r.doc.parameters.size(), 1u);
  EXPECT_DOUBLE_EQ(r.doc.parameters[0].value, 3.048);
}

TEST(Language, SetOverridesAParameter) {
  const std::string text = std::string(kModel) +
                           "param rate = 1 deg/s\n"
                           "action A { start at 0 s  do joint J1 rate = rate  until J1.angle reaches 60 deg }\n"
                           "stop when all done";
  LoadOptions o = test::options();
  o.overrides = {{"rate", "2 deg/s"}};
  const LoadResult r = test::load(text, o);
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  EXPECT_TRUE(r.doc.parameters[0].overridden);
  EXPECT_DOUBLE_EQ(r.doc.scenario.action("A")->setting("rate")->value, 2 * kDeg);
}

TEST(Language, SetIsCheckedForNameAndDimension) {
  const std::string text = "param rate = 1 deg/s\n";
  LoadOptions o = test::options();
  o.overrides = {{"rte", "2 deg/s"}, {"rate", "2 m/s"}, {"rate", "2"}};
  const LoadResult r = test::load(text, o);
  ASSERT_EQ(r.diagnostics.all().size(), 3u) << test::all_text(r);
  EXPECT_EQ(r.diagnostics.all()[0].code, "L02");
  EXPECT_EQ(r.diagnostics.all()[0].message, "--set: undefined parameter 'rte'");
  EXPECT_EQ(r.diagnostics.all()[0].hint, "did you mean 'rate'?");
  EXPECT_EQ(r.diagnostics.all()[1].message,
            "dimension mismatch: --set rate needs angular velocity (rad/s), got velocity (m/s)");
  EXPECT_EQ(r.sources.line_col(r.diagnostics.all()[1].loc), (std::pair<int, int>{1, 6}));
  EXPECT_EQ(r.diagnostics.all()[2].message,
            "bare number where a unit is required: --set rate needs angular velocity (rad/s)");
}

TEST(Language, NumbersDoNotAcceptInfOrNan) {
  // `inf` and `nan` are names, not numbers: with no such parameter they are undefined.
  const LoadResult r = test::load("param a = inf\nparam b = nan * 1 m\nparam c = 1e3 m\n");
  ASSERT_EQ(r.diagnostics.error_count(), 2u) << test::all_text(r);
  for (const auto& d : r.diagnostics.all()) EXPECT_EQ(d.code, "L08");
  ASSERT_EQ(r.doc.parameters.size(), 1u);
  EXPECT_DOUBLE_EQ(r.doc.parameters[0].value, 1000);
}

TEST(Language, KeywordsNeedABoundary) {
  // `done` and `doing` are not the keyword `do`; `startle` is not `start`.
  const LoadResult r = test::load(std::string(kModel) + "param doing = 1 s\nparam startle = 2 s\n");
  EXPECT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  EXPECT_EQ(r.doc.parameters.size(), 2u);
}

TEST(Language, UnitOnTheNextLineIsNotAUnit) {
  // `1e-6` followed by `atol =` on the same line, and a bare number at the end of a line.
  const LoadResult r = test::load("integrator rk4 { step = 1 ms  rtol = 1e-6  atol = 1e-9 }\n");
  EXPECT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  EXPECT_DOUBLE_EQ(r.doc.model.integrator.step, 1e-3);
  EXPECT_DOUBLE_EQ(r.doc.model.integrator.rtol.value_or(0), 1e-6);
  EXPECT_DOUBLE_EQ(r.doc.model.integrator.atol.value_or(0), 1e-9);
}

TEST(Language, ParamShadowingAUnitIsRejected) {
  const LoadResult r = test::load("param t = 5 s\n");
  ASSERT_EQ(r.diagnostics.error_count(), 1u);
  EXPECT_EQ(r.diagnostics.all()[0].code, "L03");
  EXPECT_EQ(r.diagnostics.all()[0].message, "parameter 't' shadows the unit 't'");
}

TEST(Language, SeveralSyntaxErrorsAreReported) {
  const LoadResult r = test::load("param a = \nparam b = 2 m\nbody X { mass = }\naction A { strat at 0 s }\n");
  std::vector<int> lines;
  for (const auto& d : r.diagnostics.all()) {
    EXPECT_EQ(d.code, "L01");
    lines.push_back(r.sources.line_col(d.loc).first);
  }
  EXPECT_EQ(lines, (std::vector<int>{2, 3, 4})) << test::all_text(r);
  // The statement right after an error is still read.
  EXPECT_EQ(r.doc.parameters.size(), 1u);
}

TEST(Language, CaretAndHintFormat) {
  const LoadResult r = test::load(std::string(kModel) +
                                  "action A { start at 0 s  do joint J1 rate = 1 deg/s  until J1.angel reaches 5 deg }\n");
  ASSERT_GE(r.diagnostics.all().size(), 1u);
  const std::string text = format_text(r.sources, r.diagnostics.all()[0]);
  const std::string path = test::source_dir() + "/tests/dsl/lint/inline.scn";
  EXPECT_EQ(text, path + ":8:60: error: unknown observable 'angel' of joint 'J1' [L02]\n"
                         "  action A { start at 0 s  do joint J1 rate = 1 deg/s  until J1.angel reaches 5 deg }\n"
                         "                                                             ^\n"
                         "  hint: did you mean 'J1.angle'?\n");
}

}  // namespace
}  // namespace scn::dsl
