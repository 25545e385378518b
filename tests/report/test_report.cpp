// scn report's data side: reading results folders (old and new column names), the
// peak-keeping decimation, the page data, the VTK series and model.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "scn/dsl/frontend.hpp"
#include "scn/report/report.hpp"
#include "scn/report/model_json.hpp"
#include "scn_test/scratch.hpp"

namespace fs = std::filesystem;
using scn::report::Json;

namespace {

fs::path fresh_dir(const std::string& name) {
  return scn::test::scratch("report_" + name);
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A folder with one body B swinging (yaw = ω t) on a wire W from a fixed point, and a
// tension spike at sample `spike`.
fs::path swinging_body(const std::string& name, int rows, int spike, bool new_names) {
  const fs::path d = fresh_dir(name);
  std::ostringstream csv;
  csv.precision(17);
  csv << "time," << (new_names ? "J.angle" : "J.q") << ",B.x,B.y,B.z,B.roll,B.pitch,B.yaw,W.length,W.span,W.tension,W.slack,A1.state\n";
  for (int i = 0; i < rows; ++i) {
    const double t = 0.1 * i, yaw = 0.01 * t;
    const double tension = 1000 + 10 * std::sin(t) + (i == spike ? 5000 : 0);
    csv << t << "," << yaw << "," << 3 * std::cos(yaw) << "," << 3 * std::sin(yaw) << ",1,0,0," << yaw << ",5,5," << tension
        << ",0," << (i == 0 ? "READY" : "ACT") << "\n";
  }
  write(d / "timeseries.csv", csv.str());
  write(d / "summary.json",
        R"({"end_reason":"all actions ended","ok":true,"end_time":)" + std::to_string(0.1 * (rows - 1)) +
            R"(,"actions":[{"id":"A1","title":"t","outcome":"done","start":0.0,"end":1.0}]})");
  write(d / "events.jsonl", "{\"t\":0,\"actor\":\"A1\",\"from\":\"READY\",\"to\":\"WAIT\"}\n"
                            "{\"t\":0,\"actor\":\"A1\",\"from\":\"WAIT\",\"to\":\"ACT\"}\n"
                            "{\"t\":0.1,\"actor\":\"A1\",\"from\":\"ACT\",\"to\":\"CHECK\"}\n"
                            "{\"t\":0.1,\"actor\":\"A1\",\"from\":\"CHECK\",\"to\":\"ACT\"}\n");
  return d;
}

const char* kModel = R"({
  "bodies": [
    {"name": "Top", "fixed": true, "shape": {"kind": "none", "size": [0,0,0]}, "center": [0,0,0],
     "pose": {"position": [0, 0, 10], "rpy": [0, 0, 0]}, "points": {"p": [0, 0, 0]}},
    {"name": "B", "fixed": false, "shape": {"kind": "box", "size": [2, 4, 6]}, "center": [1, 0, 0],
     "points": {"hook": [0, 0, 3]}}],
  "joints": [{"name": "J", "kind": "revolute", "parent": "Top", "child": "B"}],
  "wires": [{"name": "W", "a": {"body": "Top", "point": "p", "position": [0, 0, 0]},
             "b": {"body": "B", "point": "hook", "position": [0, 0, 3]}, "parts": 1}],
  "actions": [{"id": "A1", "title": "t", "kind": "joint", "target": "J", "interval": 0,
               "trigger": {"kind": "time", "time": 0}}],
  "guards": []
})";

std::vector<double> numbers_of(const std::string& xml, const std::string& array_name) {
  const auto a = xml.find("Name=\"" + array_name + "\"");
  const auto b = xml.find('>', a) + 1, e = xml.find("</DataArray>", b);
  std::istringstream is(xml.substr(b, e - b));
  std::vector<double> v;
  for (double x; is >> x;) v.push_back(x);
  return v;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

TEST(ReportDecimate, KeepsEveryBucketsExtremesAndBothEnds) {
  const std::size_t n = 173000, buckets = 500;
  std::vector<double> a(n), b(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = std::sin(0.001 * static_cast<double>(i)) + (i % 9973 == 0 ? 7.0 : 0.0);
    b[i] = std::cos(0.0007 * static_cast<double>(i)) - (i == 123457 ? 9.0 : 0.0);
  }
  b[5000] = std::nan("");
  const auto keep = scn::report::decimate_min_max({&a, &b}, n, buckets);
  ASSERT_LE(keep.size(), 2 * buckets * 2 + 2);
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep.back(), n - 1);
  EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
  EXPECT_EQ(std::adjacent_find(keep.begin(), keep.end()), keep.end());
  // In every bucket the kept samples reach the bucket's own maximum and minimum exactly.
  for (std::size_t k = 0; k < buckets; ++k) {
    const std::size_t lo = n * k / buckets, hi = n * (k + 1) / buckets;
    for (const std::vector<double>* s : {&a, &b}) {
      double mx = -1e300, mn = 1e300, kmx = -1e300, kmn = 1e300;
      for (std::size_t i = lo; i < hi; ++i) {
        if (std::isnan((*s)[i])) continue;
        mx = std::max(mx, (*s)[i]);
        mn = std::min(mn, (*s)[i]);
      }
      for (std::size_t i : keep) {
        if (i < lo || i >= hi || std::isnan((*s)[i])) continue;
        kmx = std::max(kmx, (*s)[i]);
        kmn = std::min(kmn, (*s)[i]);
      }
      EXPECT_EQ(kmx, mx) << "bucket " << k;
      EXPECT_EQ(kmn, mn) << "bucket " << k;
    }
  }
  EXPECT_NE(std::find(keep.begin(), keep.end(), 123457u), keep.end());  // the single dip
}

TEST(ReportDecimate, ShortSeriesAreKeptWhole) {
  std::vector<double> a(100, 1.0);
  EXPECT_EQ(scn::report::decimate_min_max({&a}, a.size(), 2000).size(), 100u);
  const auto u = scn::report::uniform_indices(1001, 11);
  ASSERT_EQ(u.size(), 11u);
  EXPECT_EQ(u.front(), 0u);
  EXPECT_EQ(u.back(), 1000u);
  EXPECT_EQ(u[5], 500u);
}

TEST(ReportResults, ReadsOldAndNewColumnNamesAndTheSidecarsUnits) {
  for (bool new_names : {false, true}) {
    const fs::path d = swinging_body(new_names ? "new" : "old", 50, 10, new_names);
    if (new_names) write(d / "timeseries.json", R"({"columns":[{"name":"J.angle","unit":"rad"},{"name":"W.tension","unit":"kN"}]})");
    const scn::report::Results r = scn::report::read_results(d.string());
    EXPECT_EQ(r.series.rows(), 50u);
    const int j = r.series.find({"J.angle", "J.q"});
    ASSERT_GE(j, 0);
    EXPECT_EQ(r.series.columns[static_cast<std::size_t>(j)].unit, "rad");
    EXPECT_EQ(r.series.columns[static_cast<std::size_t>(r.series.find("W.tension"))].unit, new_names ? "kN" : "N");
    const auto& state = r.series.values[static_cast<std::size_t>(r.series.find("A1.state"))];
    EXPECT_EQ(state[0], 0.0);  // READY
    EXPECT_EQ(state[1], 2.0);  // ACT
    EXPECT_EQ(r.events_total, 4u);
    EXPECT_EQ(r.events.size(), 2u);  // the ACT↔CHECK steps are not marks
  }
}

TEST(ReportResults, BadFoldersSayWhichFileAndWhatToDo) {
  try {
    scn::report::read_results("/nonexistent/scn");
    FAIL();
  } catch (const scn::report::ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("no such folder"), std::string::npos);
  }
  const fs::path d = swinging_body("short_row", 5, 0, false);
  write(d / "timeseries.csv", "time,a,b\n0,1,2\n0.1,1\n");
  try {
    scn::report::read_results(d.string());
    FAIL();
  } catch (const scn::report::ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("timeseries.csv:3: expected 3 fields"), std::string::npos) << e.what();
  }
  fs::remove(d / "summary.json");
  EXPECT_THROW(scn::report::read_results(d.string()), scn::report::ReportError);
}

TEST(ReportPageData, PlotsKeepThePeakAndShowTheVerdictField) {
  const int rows = 20000, spike = 12345;
  const fs::path d = swinging_body("page", rows, spike, true);
  write(d / "model.json", kModel);
  scn::report::Results r = scn::report::read_results(d.string());
  scn::report::PageOptions o;
  o.buckets = 100;
  o.frames = 50;
  Json p = scn::report::page_data(r, o);
  EXPECT_TRUE(p["verdict"].is_null());
  const Json* tension = nullptr;
  for (const Json& c : p["charts"]) {
    if (c["id"] == "tension") tension = &c;
  }
  ASSERT_NE(tension, nullptr);
  EXPECT_EQ((*tension)["unit"], "kN");
  EXPECT_LE((*tension)["t"].size(), 2u * 100u + 2u);
  const auto& y = (*tension)["y"][0];
  const double peak = *std::max_element(y.begin(), y.end(), [](const Json& a, const Json& b) { return a.get<double>() < b.get<double>(); });
  EXPECT_NEAR(peak, (1000 + 10 * std::sin(0.1 * spike) + 5000) / 1e3, 1e-5);
  EXPECT_EQ(p["replay"]["t"].size(), 50u);
  EXPECT_EQ(p["replay"]["bodies"]["B"].size(), 50u * 6u);

  r.summary["verdict"] = Json::parse(R"({"status":"FAIL","checks":[{"name":"hook load","subject":"W","value":2,"limit":1,
      "unit":"MN","margin":-1,"time_of_worst":3,"status":"FAIL"}],"warnings":[]})");
  p = scn::report::page_data(r, o);
  EXPECT_EQ(p["verdict"]["checks"][0]["status"], "FAIL");
}

// A body's `.load` is what its supports carry, not a hook load: it gets a chart of its own,
// and the hook loads stay the tensions of the wires that end on each body.
TEST(ReportPageData, SupportLoadsAreNotHookLoads) {
  const fs::path d = fresh_dir("support_load");
  write(d / "timeseries.csv", "time,J.angle,B.x,B.y,B.z,B.roll,B.pitch,B.yaw,W.tension,B.load\n"
                              "0,0,0,0,1,0,0,0,0,9000\n1,0,0,0,1,0,0,0,4000,5000\n2,0,0,0,1,0,0,0,9000,0\n");
  write(d / "summary.json", R"({"end_reason":"all actions ended","ok":true,"end_time":2,"actions":[]})");
  write(d / "events.jsonl", "");
  write(d / "model.json", kModel);
  scn::report::PageOptions o;
  o.buckets = 100;
  o.frames = 3;
  const Json p = scn::report::page_data(scn::report::read_results(d.string()), o);
  const Json *hook = nullptr, *support = nullptr;
  for (const Json& c : p["charts"]) {
    if (c["id"] == "hook") hook = &c;
    if (c["id"] == "support") support = &c;
  }
  ASSERT_NE(hook, nullptr);
  ASSERT_NE(support, nullptr);
  ASSERT_EQ((*hook)["y"].size(), 1u);
  EXPECT_EQ((*hook)["y"][0].back().get<double>(), 9.0);  // W's 9 kN on B, not B.load
  ASSERT_EQ((*support)["y"].size(), 1u);
  EXPECT_EQ((*support)["y"][0].front().get<double>(), 9.0);  // B.load at t = 0: 9 kN
}

TEST(ReportVtk, BoxCornersAndWireEndsFollowTheBodyPose) {
  const fs::path d = swinging_body("vtk", 200, 0, false);
  write(d / "model.json", kModel);
  const scn::report::Results r = scn::report::read_results(d.string());
  const fs::path out = fresh_dir("vtk_out");
  const auto s = scn::report::write_vtk(r, out.string(), 3);
  EXPECT_EQ(s.frames, 3u);
  const std::string pvd = read(out / "scene.pvd");
  EXPECT_EQ(std::count(pvd.begin(), pvd.end(), '\n'), 3 + 2 * 3 + 2);
  const std::size_t last = 199;
  const double yaw = 0.01 * 0.1 * static_cast<double>(last), px = 3 * std::cos(yaw), py = 3 * std::sin(yaw);
  const std::string bodies = read(out / "bodies_00002.vtp");
  EXPECT_NE(bodies.find("NumberOfPoints=\"9\""), std::string::npos);  // Top's marker + 8 corners
  EXPECT_NE(bodies.find("NumberOfPolys=\"12\""), std::string::npos);
  const auto pts = numbers_of(bodies, "Points");
  ASSERT_EQ(pts.size(), 27u);
  // Top (no shape) is a vertex at its fixed pose.
  EXPECT_DOUBLE_EQ(pts[2], 10.0);
  // Box: centroid at p + Rz(yaw)·center, corners at half-diagonal distance √(1+4+9).
  double cx = 0, cy = 0, cz = 0;
  for (int k = 1; k < 9; ++k) {
    cx += pts[3 * k] / 8;
    cy += pts[3 * k + 1] / 8;
    cz += pts[3 * k + 2] / 8;
  }
  EXPECT_NEAR(cx, px + std::cos(yaw), 1e-6);
  EXPECT_NEAR(cy, py + std::sin(yaw), 1e-6);
  EXPECT_NEAR(cz, 1.0, 1e-6);
  for (int k = 1; k < 9; ++k) {
    EXPECT_NEAR(std::hypot(pts[3 * k] - cx, pts[3 * k + 1] - cy, pts[3 * k + 2] - cz), std::sqrt(14.0), 1e-6);
  }
  const std::string wires = read(out / "wires_00002.vtp");
  const auto w = numbers_of(wires, "Points");
  ASSERT_EQ(w.size(), 6u);
  EXPECT_DOUBLE_EQ(w[2], 10.0);  // fixed end
  EXPECT_NEAR(w[3], px, 1e-6);   // hook at body (0, 0, 3): straight above the origin
  EXPECT_NEAR(w[4], py, 1e-6);
  EXPECT_NEAR(w[5], 4.0, 1e-6);
  EXPECT_NEAR(numbers_of(wires, "tension")[0], 1000 + 10 * std::sin(0.1 * last), 1e-3);
}

TEST(ReportModelJson, DescribesShapesWireEndsAndTriggers) {
  const char* text = R"(
body Base { fixed = true  point top = [0, 0, 10] m }
body Block { mass = 1 t  shape = cylinder(1 m, 3 m)  com = [0, 0, 0.5] m  point hook = [0, 0, 1.5] m }
wire W1 { from = Base.top  to = Block.hook  length = 8 m  EA = 100 MN }
force gravity G { }
init { Block.position = [0, 0, 0.5] m  W1.length = 8 m }
action A1 "pay out" { start at 1 min  do wire W1 rate = 0.1 m/min  until W1.length reaches 9 m }
action A2 "in" { start after A1  interval 10 s  do wire W1 rate = -0.1 m/min  until W1.length reaches 8 m }
action A3 "again" { start after A1 & A2  do wire W1 rate = 0.1 m/min  until W1.length reaches 9 m }
)";
  const scn::dsl::LoadResult r = scn::dsl::load_text("inline.scn", text);
  for (const auto& d : r.diagnostics.all()) ADD_FAILURE() << scn::dsl::format_text(r.sources, d);
  ASSERT_EQ(r.diagnostics.error_count(), 0u);
  const Json j = Json::parse(scn::runtime::model_json(scn::runtime::describe_model(r.doc)));
  ASSERT_EQ(j["bodies"].size(), 2u);
  EXPECT_EQ(j["bodies"][0]["pose"]["position"], Json::parse("[0, 0, 0]"));
  EXPECT_EQ(j["bodies"][1]["shape"]["kind"], "cylinder");
  EXPECT_EQ(j["bodies"][1]["shape"]["size"], Json::parse("[1, 1, 3]"));
  EXPECT_EQ(j["bodies"][1]["center"], Json::parse("[0, 0, 0.5]"));
  EXPECT_EQ(j["wires"][0]["a"]["position"], Json::parse("[0, 0, 10]"));
  EXPECT_EQ(j["wires"][0]["b"]["body"], "Block");
  EXPECT_EQ(j["actions"][0]["trigger"]["kind"], "time");
  EXPECT_DOUBLE_EQ(j["actions"][0]["trigger"]["time"].get<double>(), 60.0);
  EXPECT_EQ(j["actions"][1]["trigger"]["ref"], "A1");
  EXPECT_DOUBLE_EQ(j["actions"][1]["interval"].get<double>(), 10.0);
  EXPECT_EQ(j["actions"][2]["trigger"]["kind"], "all");
  EXPECT_EQ(j["actions"][2]["trigger"]["args"].size(), 2u);
}

TEST(ReportPageHtml, TextFromTheRunCannotEndTheDataBlock) {
  std::string assets;
  try {
    assets = scn::report::find_assets();
  } catch (const scn::report::ReportError& e) {
    GTEST_SKIP() << e.what();
  }
  const fs::path d = swinging_body("html", 20, 0, false);
  scn::report::Results r = scn::report::read_results(d.string());
  r.summary["actions"][0]["title"] = "</script><!-- <b> @@SCRIPT@@";
  scn::report::PageOptions o;
  o.assets_dir = assets;
  const std::string page = scn::report::page_html(r, o);
  const std::string open = "<script type=\"application/json\" id=\"scn-data\">";
  const auto b = page.find(open) + open.size(), e = page.find("</script>", b);
  ASSERT_NE(e, std::string::npos);
  const Json back = Json::parse(page.substr(b, e - b));
  EXPECT_EQ(back["summary"]["actions"][0]["title"], "</script><!-- <b> @@SCRIPT@@");
  EXPECT_EQ(page.find("@@TITLE@@"), std::string::npos);  // every marker filled, once
  EXPECT_NE(page.find("default-src 'none'"), std::string::npos);
}

// A 2 × 2 sweep over mass × rate, plus a third parameter that doubles every cell: the
// operability cell gathers its two cases (fail when one failed, the smallest margin).
namespace {
Json sweep_case(const std::string& id, const char* mass, const char* rate, const char* seed, Json passed, double margin,
                double tension) {
  Json c;
  c["id"] = id;
  c["params"] = {{"mass", mass}, {"rate", rate}, {"seed", seed}};
  c["status"] = passed.is_null() ? "incomplete" : "ok";
  c["passed"] = passed;
  c["verdict"] = passed.is_boolean() ? Json(passed.get<bool>() ? "pass" : "fail") : Json(nullptr);
  c["margin"] = margin;
  c["max_tension"] = {{"W1", tension}};
  c["max_tension_overall"] = tension;
  return c;
}
}  // namespace

TEST(ReportSweep, OperabilityCellsGatherTheOtherParameters) {
  Json s;
  s["parameters"] = {"mass", "rate", "seed"};
  for (const char* p : {"mass", "rate", "seed"}) s["values"][p] = Json::array();
  for (const char* m : {"40 t", "60 t"}) s["values"]["mass"].push_back({{"text", m}});
  for (const char* r : {"1 m/min", "3 m/min"}) s["values"]["rate"].push_back({{"text", r}});
  for (const char* k : {"1", "2"}) s["values"]["seed"].push_back({{"text", k}});
  s["wires"] = {"W1"};
  s["counts"] = {{"cases", 8}, {"passed", 6}};
  s["cases"] = {sweep_case("0001", "40 t", "1 m/min", "1", true, 0.50, 4e5), sweep_case("0002", "40 t", "1 m/min", "2", true, 0.40, 4.1e5),
                sweep_case("0003", "40 t", "3 m/min", "1", true, 0.30, 4.5e5), sweep_case("0004", "40 t", "3 m/min", "2", true, 0.35, 4.4e5),
                sweep_case("0005", "60 t", "1 m/min", "1", true, 0.20, 6e5), sweep_case("0006", "60 t", "1 m/min", "2", nullptr, 0.25, 6e5),
                sweep_case("0007", "60 t", "3 m/min", "1", false, -0.05, 7e5), sweep_case("0008", "60 t", "3 m/min", "2", true, 0.10, 6.8e5)};
  // Case 0007 failed its verdict on the hook load: the cell names the check, the case's row
  // its worst value against the limit and when.
  const Json hook = {{"name", "dynamic hook load"}, {"subject", "W1"}, {"value", 7e5}, {"limit", 6.5e5}, {"unit", "N"},
                     {"margin", -0.05}, {"time_of_worst", 12.5}};
  s["cases"][6]["failing_checks"] = Json::array({hook});
  s["cases"][6]["worst_check"] = hook;
  scn::report::SweepPageOptions o;
  const std::string page = scn::report::sweep_page_html(s, o);
  // Rows in the order of values.mass, cells in the order of values.rate.
  const auto row40 = page.find("<tr><th>40 t</th>"), row60 = page.find("<tr><th>60 t</th>");
  ASSERT_NE(row40, std::string::npos);
  ASSERT_NE(row60, std::string::npos);
  const std::string r40 = page.substr(row40, page.find("</tr>", row40) - row40);
  const std::string r60 = page.substr(row60, page.find("</tr>", row60) - row60);
  EXPECT_NE(r40.find("title=\"cases 0001 0002\">pass<br><small>margin 40 %"), std::string::npos) << r40;
  EXPECT_NE(r40.find("title=\"cases 0003 0004\">pass<br><small>margin 30 %"), std::string::npos) << r40;
  EXPECT_NE(r60.find("class=\"open\""), std::string::npos) << r60;  // 0006 not complete
  EXPECT_NE(r60.find("class=\"fail\" title=\"cases 0007 0008\">fail<br><small>dynamic hook load</small><br><small>margin -5 %"),
            std::string::npos) << r60;
  const auto row7 = page.find("<tr><td class=\"fail\">0007</td>");
  ASSERT_NE(row7, std::string::npos);
  const std::string c7 = page.substr(row7, page.find("</tr>", row7) - row7);
  EXPECT_NE(c7.find("<td>dynamic hook load W1: 700000 N against 650000 N at t = 12.5 s</td>"), std::string::npos) << c7;
  EXPECT_NE(page.find("maximum tension of W1 (8 cases)"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);  // static: nothing to run, nothing to fetch

  o.rows = "rate";
  o.cols = "seed";
  EXPECT_NE(scn::report::sweep_page_html(s, o).find("Operability: rate × seed"), std::string::npos);
  o.rows = "weight";
  try {
    (void)scn::report::sweep_page_html(s, o);
    FAIL() << "an unknown parameter was accepted";
  } catch (const scn::report::ReportError& e) {
    EXPECT_NE(std::string(e.what()).find("no parameter 'weight' (its parameters: mass, rate, seed)"), std::string::npos)
        << e.what();
  }
}
