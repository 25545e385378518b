// The front end on hostile input: nesting deeper than the grammar allows, very long chains,
// bytes that are not UTF-8, byte order marks, CR line ends, missing imports.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scn/dsl/plan.hpp"
#include "scn/dsl/text.hpp"
#include "test_util.hpp"

namespace scn::dsl {
namespace {

const std::string kModel = R"(
multibody m {
  body Base { fixed = true }
  body Arm { mass = 1 kg  shape = box(0.1 m, 0.1 m, 1 m) }
  joint J1 { kind = revolute  parent = Base  child = Arm  axis = [0, 1, 0] }
}
)";

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

const char* const kTooDeep =
    "nesting deeper than 100 levels (parentheses, brackets, 'not', unary '-', trigger groups or blocks); "
    "split the expression into parameters";

void expect_too_deep(const std::string& text, int line, int col) {
  const LoadResult r = test::load(text);
  ASSERT_GE(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const Diagnostic& d = r.diagnostics.all().front();
  EXPECT_EQ(d.code, "L01");
  EXPECT_EQ(d.message, kTooDeep);
  const auto [l, c] = r.sources.line_col(d.loc);
  EXPECT_EQ(l, line);
  EXPECT_EQ(c, col);
}

// 100 levels are accepted; the error is at the first token inside the 101st level, for every
// recursive form ("param p = " is 10 columns, so 101 openings end at column 111).
TEST(Robustness, NestingLimitParentheses) {
  EXPECT_EQ(test::load("param p = " + repeat("(", 100) + "1 m" + repeat(")", 100) + "\n").diagnostics.error_count(), 0u);
  expect_too_deep("param p = " + repeat("(", 5000) + "1 m" + repeat(")", 5000) + "\n", 1, 112);
}
TEST(Robustness, NestingLimitUnaryMinus) { expect_too_deep("param p = " + repeat("-", 5000) + "1 m\n", 1, 112); }
TEST(Robustness, NestingLimitNot) {
  expect_too_deep(kModel + "action A1 {\n  start at 0 s\n  do normal\n  until " + repeat("not ", 5000) + "J1.angle > 1 deg\n}\n",
                  10, 413);  // "  until " + 101 x "not "
}
TEST(Robustness, NestingLimitTrigger) {
  expect_too_deep(kModel + "action A1 {\n  start " + repeat("(", 5000) + "at 0 s" + repeat(")", 5000) + "\n}\n", 8, 110);
}
TEST(Robustness, NestingLimitBlocks) { expect_too_deep(repeat("body B {\n", 5000) + repeat("}\n", 5000), 102, 1); }
TEST(Robustness, NestingLimitVectorsAndCalls) {
  expect_too_deep("param p = " + repeat("[", 5000) + "1" + repeat("]", 5000) + "\n", 1, 112);
  expect_too_deep("param p = " + repeat("f(", 5000) + "1" + repeat(")", 5000) + "\n", 1, 213);
}

// An `or` of 8 000 terms is a balanced tree (13 levels), not a chain that overflows a pass.
TEST(Robustness, LongOrChain) {
  std::string terms;
  for (int i = 0; i < 8000; ++i) terms += std::string(i ? " or " : "") + "J1.angle > " + std::to_string(i % 90) + " deg";
  const LoadResult r = test::load(kModel + "action A1 {\n  start at 0 s\n  do joint J1 rate = 1 deg/s\n  until " + terms +
                                  "\n}\nstop when all done\n");
  EXPECT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  ASSERT_TRUE(r.doc.scenario.actions.front().until);
  // ceil(log2 8000) = 13 levels of `or`, then a relation over two leaves (height 2).
  EXPECT_EQ(r.doc.scenario.actions.front().until->height, 15);
}

TEST(Robustness, LongArithmeticChainIsBounded) {
  const LoadResult r = test::load(kModel + "action A1 {\n  start at 0 s\n  do normal\n  until " +
                                  repeat("J1.angle + ", 3000) + "J1.angle > 1 deg\n}\n");
  bool found = false;
  for (const auto& d : r.diagnostics.all())
    found = found || d.message == "expression too deep: more than 256 operations on one path";
  EXPECT_TRUE(found) << test::all_text(r);
}

TEST(Robustness, TenThousandWayJoinPlans) {
  std::string text = kModel;
  std::string join;
  for (int i = 0; i < 10000; ++i) {
    text += "action B" + std::to_string(i) + " { start at 0 s  do normal  until elapsed " + std::to_string(1 + i % 7) + " s }\n";
    join += std::string(i ? " & " : "") + "B" + std::to_string(i);
  }
  text += "action Z { start after " + join + "  do normal  until elapsed 1 s }\nstop when all done\n";
  const LoadResult r = test::load(text);
  EXPECT_EQ(r.diagnostics.error_count(), 0u);
  const Plan p = make_plan(r.doc, builtin_manifests());
  const PlannedAction* z = p.find("Z");
  ASSERT_TRUE(z && z->start);
  EXPECT_EQ(*z->start, 7.0);  // the longest predecessor ends at 7 s
}

TEST(Robustness, ByteOrderMarkIsSkipped) {
  const LoadResult r = test::load("\xEF\xBB\xBFparam a = 1 m\n");
  EXPECT_EQ(r.diagnostics.all().size(), 0u) << test::all_text(r);
}

TEST(Robustness, CarriageReturnLineEnds) {
  const LoadResult r = test::load("param a = 1 m\rparam b = 2 q\rparam c = 3 m\r");
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const auto [line, col] = r.sources.line_col(r.diagnostics.all()[0].loc);
  EXPECT_EQ(line, 2);
  EXPECT_EQ(col, 13);
}

TEST(Robustness, ColumnsAndCaretInCodePoints) {
  // "é" is two bytes; the unknown unit starts at the 14th character.
  const LoadResult r = test::load("param a = 1 m # é\nparam é = 2 q\n");
  ASSERT_GE(r.diagnostics.all().size(), 1u);
  const Diagnostic& d = r.diagnostics.all()[0];
  const auto [line, col] = r.sources.line_col(d.loc);
  EXPECT_EQ(line, 2);
  EXPECT_EQ(col, 7);
  EXPECT_EQ(d.message, "expected identifier, found '\xC3\xA9'");  // the whole character
  const std::string text = format_text(r.sources, d);
  EXPECT_NE(text.find("  param é = 2 q\n        ^\n"), std::string::npos) << text;
}

TEST(Robustness, InvalidUtf8IsReplacedInJson) {
  const LoadResult r = test::load("param \xe9 = 1 m\n");
  const std::string json = format_json(r.sources, r.diagnostics.all());
  EXPECT_TRUE(is_valid_utf8(json));
  EXPECT_NE(json.find("found '\xEF\xBF\xBD'"), std::string::npos) << json;
}

TEST(Robustness, Utf8Helpers) {
  EXPECT_TRUE(is_valid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"));
  EXPECT_FALSE(is_valid_utf8("caf\xE9"));
  EXPECT_FALSE(is_valid_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xED\xA0\x80"));      // surrogate
  EXPECT_FALSE(is_valid_utf8("\xF4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_EQ(valid_utf8("a\xE9z"), "a\xEF\xBF\xBDz");
  EXPECT_EQ(utf8_length("caf\xC3\xA9"), 4u);
}

TEST(Robustness, MissingImportDoesNotCascade) {
  const LoadResult r = test::load(kModel + "import std.unit\naction A1 {\n  start at 0 s\n  do joint J1 rate = 1 foo/s\n"
                                           "  until J1.angle reaches speed\n}\n");
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  EXPECT_EQ(r.diagnostics.all()[0].message, "cannot find import std.unit");
}

TEST(Robustness, UndefinedStopConditionGivesNoL11) {
  const LoadResult r = test::load(kModel + "action A1 {\n  start at 0 s\n  do joint J1 rate = 1 deg/s\n"
                                           "  until J1.angle > 10 deg\n}\nstop when A4\n");
  for (const auto& d : r.diagnostics.all()) EXPECT_NE(d.code, "L11") << test::all_text(r);
  EXPECT_EQ(r.diagnostics.error_count(), 1u) << test::all_text(r);
}

TEST(Robustness, DurationsUseTheLanguage) {
  double s = 0;
  std::string why;
  EXPECT_TRUE(parse_duration("600", s, why));
  EXPECT_EQ(s, 600);
  EXPECT_TRUE(parse_duration("10 min", s, why));
  EXPECT_EQ(s, 600);
  EXPECT_TRUE(parse_duration("1 h + 30 min", s, why));
  EXPECT_EQ(s, 5400);
  EXPECT_FALSE(parse_duration("0x10", s, why));
  EXPECT_FALSE(parse_duration("10 m", s, why));
  EXPECT_EQ(why, "expected a time, got length (m)");
  EXPECT_FALSE(parse_duration("0 s", s, why));
  EXPECT_FALSE(parse_duration("nan", s, why));
}

}  // namespace
}  // namespace scn::dsl

namespace scn::dsl {
namespace {

void expect_l18(const std::string& text, const std::string& message, int col) {
  const LoadResult r = test::load(text);
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.code, "L18");
  EXPECT_EQ(d.message, message);
  EXPECT_EQ(r.sources.line_col(d.loc).second, col);
}

TEST(InvalidValues, NotFinite) {
  expect_l18("param a = 0 t / 0\n", "division by zero: the value is not a finite number", 15);  // at the /
  expect_l18("param a = 1 deg/s / 0\n", "division by zero: the value is not a finite number", 19);
  expect_l18("param a = 1e308 h\n", "number out of range: h makes it larger than 1.8e308 in SI", 11);
}

// A second error at the first line it applies to; expects exactly one diagnostic.
void expect_one(const std::string& text, const std::string& code, const std::string& message, int line, int col) {
  const LoadResult r = test::load(text);
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.code, code) << test::all_text(r);
  EXPECT_EQ(d.message, message);
  EXPECT_EQ(r.sources.line_col(d.loc), std::make_pair(line, col)) << test::all_text(r);
}

const std::string kWired = R"(body Base { fixed = true  point top = [0, 0, 10] m }
body Block { mass = 50 t  shape = box(4 m, 4 m, 2 m)  point hook = [0, 0, 1] m }
)";

// Beyond the largest double (1.8e308): the number itself, not "expected expression".
TEST(InvalidValues, NumberBeyondDoubleRange) {
  expect_l18("param a = 1e400\n", "number out of range: larger than 1.8e308", 11);
  expect_l18("param a = 2 m + 1.5e999999999999 m\n", "number out of range: larger than 1.8e308", 17);
  // Below the smallest double the value is 0, like any other underflow; the largest is kept.
  EXPECT_EQ(test::load("param a = 1e-400\nparam b = 1.7976931348623157e308\n").diagnostics.all().size(), 0u);
}

TEST(InvalidValues, IntegerOverflow) {
  expect_one(kWired + "wire W1 { from = Base.top  to = Block.hook  length = 5 m  EA = 500 MN  parts = 3000000000 }\n",
             "L18", "integer out of range: parts = 3e+09 is larger than 2147483647", 3, 80);
}

TEST(InvalidValues, NegativeWireStiffnessAndDamping) {
  expect_one(kWired + "wire W1 { from = Base.top  to = Block.hook  length = 5 m  EA = -500 MN }\n", "L07",
             "EA must be > 0 (got -5e+08 N)", 3, 65);  // at the number after the sign
  expect_one(kWired + "wire W1 { from = Base.top  to = Block.hook  length = 5 m  EA = 500 MN  damping = -1 kN.s/m }\n",
             "L07", "wire damping must be >= 0 (got -1000 N.s/m)", 3, 83);
}

TEST(InvalidValues, NegativeTimes) {
  const std::string head = kModel + "action A1 {\n";  // kModel ends on line 6
  expect_one(head + "  start at -5 s\n  do normal\n  until elapsed 1 s\n}\n", "L07",
             "a start time must be >= 0 s (the scenario starts at t = 0), got -5 s", 8, 13);
  expect_one(head + "  start at 0 s\n  do normal\n  until elapsed -1 s\n}\n", "L07", "elapsed needs a time >= 0 s, got -1 s",
             10, 17);
  expect_one(head + "  start at 0 s\n  do normal\n  until elapsed 1 s\n}\nguard G when J1.angle > 5 deg hold -2 s\n",
             "L07", "hold must be >= 0 s, got -2 s", 12, 37);
}

TEST(InvalidValues, MovingBodyWithoutMass) {
  const LoadResult r = test::load("body Base { fixed = true }\nbody Arm { shape = box(1 m, 1 m, 1 m) }\n");
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.code, "L04");
  EXPECT_EQ(d.message, "body 'Arm' moves but has no mass");
  EXPECT_EQ(d.hint, "give it 'mass = ...' (or 'density = ...' with a shape), or 'fixed = true'");
  EXPECT_EQ(r.sources.line_col(d.loc), std::make_pair(2, 6));
}

// Exponents are kept within the 8 bits a dimension stores: m^257 is not m.
TEST(InvalidValues, UnitExponentOutOfRange) {
  expect_l18("param a = 1 m^257\n", "unit exponent out of range: m^257 (at most 127 in magnitude)", 15);
  expect_l18("param a = 1 m^100.m^100\n",
             "unit exponent out of range: m^100.m^100 (a dimension's exponent must stay within +-127)", 19);
  expect_l18("param a = 1 m^100 * 1 m^100\n", "unit exponent out of range: a dimension's exponent must stay within +-127", 19);
  EXPECT_EQ(test::load("param a = 1 m^127 / 1 m^127\n").diagnostics.all().size(), 0u);
  EXPECT_EQ(test::load("param a = 1 m^99999999999999999999\n").diagnostics.error_count(), 1u);
}

// An expectation that fails names what the language expected, never a C++ type.
TEST(Messages, ExpectationsNameLanguage) {
  const std::string action = kModel + "action A1 {\n  start at 0 s\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {action + "  do\n}\n",
       "expected an actor kind after 'do' (e.g. 'do joint J1 rate = 1 deg/s', 'do normal'), found '}'"},
      {"param p = ( )\n", "expected expression, found ')'"},
      {"param p = [ ]\n", "expected expression, found ']'"},
      {"param p = - )\n", "expected value, found ')'"},
      {"param p = elapsed )\n", "expected value, found ')'"},
      {action + "  do normal\n  until not )\n}\n", "expected condition, found ')'"},
      {kModel + "action A1 {\n  start ( )\n}\n", "expected trigger (at <time>, after <action>, <guard>), found ')'"},
      {kModel + "guard G when J1.angle > 1 deg interrupt )\n", "expected action name, found ')'"},
  };
  for (const auto& [text, message] : cases) {
    const LoadResult r = test::load(text);
    ASSERT_GE(r.diagnostics.all().size(), 1u) << text;
    EXPECT_EQ(r.diagnostics.all()[0].code, "L01") << text;
    EXPECT_EQ(r.diagnostics.all()[0].message, message) << text;
  }
}

TEST(Messages, ActorWithoutTarget) {
  const LoadResult r = test::load(kModel + "action A1 {\n  start at 0 s\n  do joint rate = 1 deg/s\n"
                                           "  until J1.angle > 10 deg\n}\nstop when all done\n");
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.code, "L04");
  EXPECT_EQ(d.message, "action 'A1': the joint actor needs a target joint");
  EXPECT_EQ(d.hint, "write the joint's name after the kind: 'do joint <joint> ...'; joints in the model: J1");
  EXPECT_EQ(r.sources.line_col(d.loc), std::make_pair(9, 6));
}

TEST(Messages, ParameterUsedBeforeItsDefinition) {
  const LoadResult r = test::load("param a = b + 1 m\nparam b = 2 m\n");
  ASSERT_EQ(r.diagnostics.all().size(), 1u) << test::all_text(r);
  const Diagnostic& d = r.diagnostics.all()[0];
  EXPECT_EQ(d.code, "L02");
  EXPECT_EQ(d.message, "parameter 'b' is used before it is defined (at " + test::source_dir() + "/tests/dsl/lint/inline.scn:2:7)");
  EXPECT_EQ(d.hint, "move 'param b' above its first use");
  EXPECT_EQ(r.sources.line_col(d.loc), std::make_pair(1, 11));
}

}  // namespace
}  // namespace scn::dsl

// Every input the fuzzer found (tests/dsl/fuzz/) loads to diagnostics: no assertion, no
// sanitizer report, every message valid UTF-8.
namespace scn::dsl {
namespace {

TEST(FuzzFindings, EachGivesDiagnostics) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const auto& e : fs::directory_iterator(test::source_dir() + "/tests/dsl/fuzz")) {
    if (e.path().extension() != ".scn") continue;
    ++files;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const LoadResult r = test::load(text.str());
    EXPECT_GE(r.diagnostics.error_count(), 1u) << e.path();
    for (const auto& d : r.diagnostics.all()) EXPECT_TRUE(is_valid_utf8(format_text(r.sources, d))) << e.path();
    EXPECT_TRUE(is_valid_utf8(format_json(r.sources, r.diagnostics.all()))) << e.path();
  }
  EXPECT_GE(files, 2);
}

}  // namespace
}  // namespace scn::dsl
