// The language's sea and air blocks: values in SI in the Document, probes as observables,
// and every diagnostic with its code, position and message.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../dsl/test_util.hpp"

namespace scn::dsl {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(SeaBlock, IsResolvedToSI) {
  const LoadResult r = test::load(R"(
sea {
  depth = 30 m  density = 1025 kg/m^3  level = 0.5 m
  waves = jonswap(hs = 2 m, tp = 8 s, gamma = 3.3, heading = 30 deg, seed = 7, components = 200)
  probe P1 at (10 m, -2 m)
}
air {
  density = 1.225 kg/m^3
  wind = npd(speed = 20 m/s, heading = 10 deg, averaging_time = 10 min, gust = on, seed = 3)
}
action A { start at 0 s  do normal  until P1.elevation > 1 m }
)");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  const env::SeaSpec& sea = r.doc.sea;
  EXPECT_TRUE(sea.present);
  EXPECT_DOUBLE_EQ(sea.depth, 30);
  EXPECT_DOUBLE_EQ(sea.density, 1025);
  EXPECT_DOUBLE_EQ(sea.level, 0.5);
  EXPECT_EQ(sea.waves.kind, env::WaveSpec::Kind::jonswap);
  EXPECT_DOUBLE_EQ(sea.waves.height, 2);
  EXPECT_DOUBLE_EQ(sea.waves.period, 8);
  EXPECT_DOUBLE_EQ(sea.waves.gamma, 3.3);
  EXPECT_DOUBLE_EQ(sea.waves.heading, 30 * kDeg);
  EXPECT_EQ(sea.waves.seed, 7u);
  EXPECT_EQ(sea.waves.components, 200);
  ASSERT_EQ(sea.probes.size(), 1u);
  EXPECT_EQ(sea.probes[0].name, "P1");
  EXPECT_DOUBLE_EQ(sea.probes[0].x, 10);
  EXPECT_DOUBLE_EQ(sea.probes[0].y, -2);
  const env::WindSpec& w = r.doc.air.wind;
  EXPECT_EQ(w.profile, env::WindSpec::Profile::npd);
  EXPECT_DOUBLE_EQ(w.speed, 20);
  EXPECT_DOUBLE_EQ(w.heading, 10 * kDeg);
  EXPECT_DOUBLE_EQ(w.averaging_time, 600);
  EXPECT_TRUE(w.gust);
  EXPECT_EQ(w.seed, 3u);
  // The probe's elevation is an observable of dimension length.
  const Expr& until = *r.doc.scenario.actions.at(0).until;
  EXPECT_EQ(until.args.at(0).op, Expr::Op::observable);
  EXPECT_EQ(until.args.at(0).target, "P1");
  EXPECT_EQ(until.args.at(0).observable, "elevation");
  EXPECT_EQ(until.args.at(0).dim, plugin::dim::length);
}

TEST(SeaBlock, RegularAndPiersonMoskowitzAndPowerLawWithDefaults) {
  LoadResult r = test::load("sea { waves = regular(height = 1.5 m, period = 10 s) }\n"
                            "air { wind = power_law(speed = 15 m/s, exponent = 0.12) }\n");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  EXPECT_EQ(r.doc.sea.waves.kind, env::WaveSpec::Kind::regular);
  EXPECT_DOUBLE_EQ(r.doc.sea.waves.height, 1.5);
  EXPECT_DOUBLE_EQ(r.doc.sea.waves.phase, 0);
  EXPECT_TRUE(std::isinf(r.doc.sea.depth));  // deep water unless given
  EXPECT_DOUBLE_EQ(r.doc.air.density, 1.225);
  EXPECT_EQ(r.doc.air.wind.profile, env::WindSpec::Profile::power_law);
  EXPECT_DOUBLE_EQ(r.doc.air.wind.exponent, 0.12);
  r = test::load("sea { waves = pierson_moskowitz(tp = 9 s, hs = 3 m, seed = 11) }\n");
  ASSERT_EQ(r.diagnostics.error_count(), 0u) << test::all_text(r);
  EXPECT_EQ(r.doc.sea.waves.kind, env::WaveSpec::Kind::pierson_moskowitz);
  EXPECT_DOUBLE_EQ(r.doc.sea.waves.gamma, 1.0);
  EXPECT_EQ(r.doc.sea.waves.components, 200);
  // Without a sea block there is no water.
  EXPECT_FALSE(test::load("gravity = [0, 0, -9.81] m/s^2\n").doc.sea.present);
}

// The first diagnostic as "line:col: message [code]".
std::string first(const std::string& text) {
  const LoadResult r = test::load(text);
  if (r.diagnostics.all().empty()) return "no diagnostic";
  const auto& d = r.diagnostics.all()[0];
  const auto [line, col] = r.sources.line_col(d.loc);
  return std::to_string(line) + ":" + std::to_string(col) + ": " + d.message + " [" + d.code + "]";
}

TEST(SeaBlock, DiagnosticsNameThePositionAndWhatIsExpected) {
  EXPECT_EQ(first("sea { depth = 30 kg }\n"), "1:15: dimension mismatch: depth needs length (m), got mass (kg) [L08]");
  EXPECT_EQ(first("sea { depth = 30 }\n"), "1:15: bare number where a unit is required: depth needs length (m) [L08]");
  EXPECT_EQ(first("sea { depht = 30 m }\n"),
            "1:7: unknown setting 'depht' of the sea (depth, density, level, waves, probe) [L02]");
  EXPECT_EQ(first("sea { depth = -5 m }\n"), "1:16: the water depth must be > 0, got -5 m [L07]");
  EXPECT_EQ(first("sea { waves = jonswop(hs = 2 m, tp = 8 s) }\n"),
            "1:15: unknown wave model 'jonswop' (regular, jonswap, pierson_moskowitz) [L02]");
  EXPECT_EQ(first("sea { waves = jonswap(hs = 2 m) }\n"), "1:15: jonswap(...) needs 'tp' [L04]");
  EXPECT_EQ(first("sea { waves = jonswap(hs = 2 m, tp = 8 m) }\n"),
            "1:38: dimension mismatch: 'tp' of jonswap needs time (s), got length (m) [L08]");
  EXPECT_EQ(first("sea { waves = jonswap(hs = 2 m, tp = 8 s, gamma = 9) }\n"),
            "1:51: 'gamma' of jonswap = 9 is outside [1, 7] (SI) [L07]");
  EXPECT_EQ(first("sea { waves = jonswap(hs = 2 m, tp = 8 s, hieght = 3 m) }\n"),
            "1:43: unknown argument 'hieght' of jonswap(hs, tp, heading, seed, components, gamma) [L02]");
  EXPECT_EQ(first("sea { waves = jonswap(hs = 2 m, tp = 8 s, components = 10.5) }\n"),
            "1:56: 'components' of jonswap must be a whole number, got 10.5 [L08]");
  EXPECT_EQ(first("sea { waves = 3 m }\n"),
            "1:15: 'waves' needs a wave model: regular(height = …, period = …), jonswap(hs = …, tp = …) or "
            "pierson_moskowitz(hs = …, tp = …) [L08]");
  EXPECT_EQ(first("sea { depth = 3 m }\nsea { depth = 4 m }\n"),
            "2:1: duplicate 'sea' block (first at " + test::source_dir() + "/tests/dsl/lint/inline.scn:1:1) [L03]");
  EXPECT_EQ(first("sea { probe P1 at (10 m, 0 s) }\n"),
            "1:26: dimension mismatch: probe y needs length (m), got time (s) [L08]");
  EXPECT_EQ(first("sea { probe P1 at (1 m, 0 m) }\naction A { start at 0 s  do normal  until P1.height > 1 m }\n"),
            "2:43: unknown observable 'height' of wave probe 'P1' [L02]");
  EXPECT_EQ(first("air { wind = npd(speed = 20 m/s, gust = yes) }\n"), "1:41: 'gust' of npd is 'on' or 'off' [L08]");
  EXPECT_EQ(first("air { wind = npd(speed = 20 m/s, averaging_time = 2 h) }\n"),
            "1:51: 'averaging_time' of npd = 7200 is outside (0, 3600] (SI) [L07]");
  // Syntax: a model call takes keyword arguments only.
  EXPECT_EQ(first("sea { waves = jonswap(2 m, 8 s) }\n"), "1:15: 'waves' needs a wave model: regular(height = …, "
                                                           "period = …), jonswap(hs = …, tp = …) or "
                                                           "pierson_moskowitz(hs = …, tp = …) [L08]");
  EXPECT_EQ(first("sea { waves = jonswap(hs = 2 m tp = 8 s) }\n"), "1:32: expected ')', found 'tp' [L01]");
  EXPECT_EQ(first("sea { probe P1 (1 m, 0 m) }\n"), "1:16: expected 'at', found '(' [L01]");
}

}  // namespace
}  // namespace scn::dsl
