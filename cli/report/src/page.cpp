// The page's data and the self-contained HTML text.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "scn/report/report.hpp"

#ifndef SCN_REPORT_BUILD_ASSETS
#define SCN_REPORT_BUILD_ASSETS ""
#endif

namespace scn::report {

namespace fs = std::filesystem;

namespace {

// Rounded to `digits` significant digits, so that the JSON stays short; NaN stays NaN (null).
double round_sig(double x, int digits) {
  if (!std::isfinite(x) || x == 0) return x;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return std::strtod(buf, nullptr);
}

std::string suffix(const std::string& name) {
  const auto d = name.rfind('.');
  return d == std::string::npos ? "" : name.substr(d + 1);
}
std::string prefix(const std::string& name) {
  const auto d = name.rfind('.');
  return d == std::string::npos ? name : name.substr(0, d);
}

struct Display {
  std::string unit;
  double factor = 1;
};
Display display_of(const std::string& si) {
  if (si == "N") return {"kN", 1e-3};
  if (si == "N.m" || si == "N m" || si == "N*m") return {"kN.m", 1e-3};
  if (si == "rad") return {"deg", 180.0 / M_PI};
  if (si == "rad/s") return {"deg/s", 180.0 / M_PI};
  return {si, 1};
}

std::string read_asset(const std::string& dir, const std::string& name) {
  const fs::path p = fs::path(dir) / name;
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ReportError("report asset " + p.string() + " is missing; run scripts/setup.sh and rebuild `scn`");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
}

// The template with every @@NAME@@ replaced by values.at(NAME), in one pass over the template
// (so text inserted for one marker is never searched for another).
std::string fill(const std::string& tpl, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t b = tpl.find("@@", pos);
    if (b == std::string::npos) break;
    const std::size_t e = tpl.find("@@", b + 2);
    if (e == std::string::npos) break;
    const auto it = values.find(tpl.substr(b + 2, e - b - 2));
    if (it == values.end()) throw ReportError("report template: unknown marker " + tpl.substr(b, e + 2 - b));
    out.append(tpl, pos, b - pos).append(it->second);
    pos = e + 2;
  }
  return out.append(tpl, pos, std::string::npos);
}

struct Entities {
  std::map<std::string, std::string> joints;  // name → kind ("" unknown)
  std::vector<std::string> wires, bodies;
};

Entities entities_of(const Results& r) {
  Entities e;
  const TimeSeries& ts = r.series;
  if (r.model.is_object()) {
    for (const Json& j : r.model.value("joints", Json::array())) e.joints[j.value("name", "")] = j.value("kind", "");
    for (const Json& w : r.model.value("wires", Json::array())) e.wires.push_back(w.value("name", ""));
    for (const Json& b : r.model.value("bodies", Json::array())) e.bodies.push_back(b.value("name", ""));
    return e;
  }
  std::set<std::string> seen;
  for (const Column& c : ts.columns) {
    const std::string s = suffix(c.name), p = prefix(c.name);
    if ((s == "q" || s == "angle") && !e.joints.count(p)) e.joints[p] = s == "angle" ? "revolute" : "";
    if (s == "tension" && seen.insert("w" + p).second) e.wires.push_back(p);
    if (s == "yaw" && seen.insert("b" + p).second) e.bodies.push_back(p);
  }
  return e;
}

struct Chart {
  std::string id, title, unit_si, note;
  std::vector<std::string> labels;
  std::vector<std::vector<double>> data;  // owned copies of derived series
  std::vector<const std::vector<double>*> series;
};

Json chart_json(const Chart& c, const std::vector<double>& time, std::size_t buckets) {
  const Display d = display_of(c.unit_si);
  const std::vector<std::size_t> keep = decimate_min_max(c.series, time.size(), buckets);
  Json j;
  j["id"] = c.id;
  j["title"] = c.title;
  j["unit"] = d.unit;
  j["labels"] = c.labels;
  j["samples"] = time.size();
  Json t = Json::array();
  for (std::size_t i : keep) t.push_back(round_sig(time[i], 9));
  j["t"] = std::move(t);
  Json ys = Json::array();
  for (const std::vector<double>* s : c.series) {
    Json y = Json::array();
    for (std::size_t i : keep) y.push_back(round_sig((*s)[i] * d.factor, 6));
    ys.push_back(std::move(y));
  }
  j["y"] = std::move(ys);
  if (!c.note.empty()) j["note"] = c.note;
  return j;
}

}  // namespace

Json page_data(const Results& r, const PageOptions& o) {
  const TimeSeries& ts = r.series;
  const std::vector<double>& time = ts.values.at(0);
  const Entities ent = entities_of(r);
  Json j;
  j["title"] = o.title.empty() ? fs::path(r.dir).lexically_normal().filename().string() : o.title;
  if (j["title"] == "") j["title"] = fs::absolute(r.dir).lexically_normal().parent_path().filename().string();
  j["summary"] = r.summary;
  j["verdict"] = r.summary.contains("verdict") ? r.summary["verdict"] : Json(nullptr);
  j["timing"] = r.timing;
  j["model"] = r.model;
  j["samples"] = ts.rows();
  j["t0"] = time.empty() ? 0.0 : time.front();
  j["t1"] = time.empty() ? 0.0 : time.back();

  // Charts: tensions, hook loads, joint coordinates, efforts.
  std::vector<Chart> charts;
  auto col = [&ts](const std::string& name) -> const std::vector<double>* {
    const int c = ts.find(name);
    return c < 0 ? nullptr : &ts.values[static_cast<std::size_t>(c)];
  };
  auto unit_of = [&ts](const std::string& name) { return ts.columns[static_cast<std::size_t>(ts.find(name))].unit; };
  {
    Chart c{"tension", "Wire tensions", "N", "", {}, {}, {}};
    for (const std::string& w : ent.wires) {
      if (const auto* s = col(w + ".tension")) {
        c.labels.push_back(w);
        c.series.push_back(s);
        c.unit_si = unit_of(w + ".tension");
      }
    }
    if (c.series.empty()) c.note = "no wire tension in the time series";
    charts.push_back(std::move(c));
  }
  {
    Chart c{"hook", "Hook loads", "N", "", {}, {}, {}};
    for (const Column& k : ts.columns) {
      if (suffix(k.name) == "hook_load") {
        c.labels.push_back(prefix(k.name));
        c.series.push_back(col(k.name));
      }
    }
    if (c.series.empty() && r.model.is_object()) {
      // The load a body hangs on: Σ tensions of the wires whose lower end (b) is on it.
      std::map<std::string, std::vector<std::string>> hung;
      for (const Json& w : r.model.value("wires", Json::array())) {
        const std::string body = w.contains("b") ? w["b"].value("body", "") : "";
        if (!body.empty() && col(w.value("name", "") + ".tension")) hung[body].push_back(w.value("name", ""));
      }
      c.data.reserve(hung.size());
      for (const auto& [body, wires] : hung) {
        std::vector<double> sum(time.size(), 0.0);
        for (const std::string& w : wires) {
          const auto* s = col(w + ".tension");
          for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += (*s)[i];
        }
        c.data.push_back(std::move(sum));
        c.labels.push_back(body);
      }
      for (const auto& d : c.data) c.series.push_back(&d);
      if (!c.series.empty()) c.note = "Σ tension of the wires ending on each body";
    }
    if (c.series.empty()) c.note = "no hook load in the time series (needs model.json or *.hook_load columns)";
    charts.push_back(std::move(c));
  }
  {
    // What the supports carry (`Block.load`, a support module's `S1.load`), when recorded: the
    // set-down and the lift-off. Not a hook load.
    Chart c{"support", "Support loads", "N", "", {}, {}, {}};
    for (const Column& k : ts.columns) {
      if (suffix(k.name) == "load" && !ent.joints.count(prefix(k.name))) {
        c.labels.push_back(prefix(k.name));
        c.series.push_back(col(k.name));
      }
    }
    if (!c.series.empty()) charts.push_back(std::move(c));
  }
  {
    Chart a{"angle", "Joint angles", "rad", "", {}, {}, {}};
    Chart p{"position", "Joint positions", "m", "", {}, {}, {}};
    for (const auto& [name, kind] : ent.joints) {
      const bool prismatic = kind == "prismatic";
      const char* first = prismatic ? ".position" : ".angle";
      std::string c = name + first;
      if (!col(c)) c = name + ".q";
      if (!col(c)) continue;
      Chart& ch = prismatic ? p : a;
      ch.labels.push_back(name);
      ch.series.push_back(col(c));
    }
    if (a.series.empty()) a.note = "no revolute joint in the time series";
    charts.push_back(std::move(a));
    if (!p.series.empty()) charts.push_back(std::move(p));
  }
  {
    Chart c{"effort", "Joint and winch efforts", "N.m", "", {}, {}, {}};
    for (const Column& k : ts.columns) {
      const std::string s = suffix(k.name);
      if (s == "torque" || s == "effort" || (s == "force" && ent.joints.count(prefix(k.name)))) {
        c.labels.push_back(k.name);
        c.series.push_back(col(k.name));
        c.unit_si = k.unit;
      }
    }
    if (c.series.empty()) c.note = "no effort in the time series (columns *.torque, *.effort or *.force)";
    charts.push_back(std::move(c));
  }
  j["charts"] = Json::array();
  for (const Chart& c : charts) j["charts"].push_back(chart_json(c, time, o.buckets));

  // Replay: poses of the moving bodies and wire states at evenly spread samples.
  const std::vector<std::size_t> frames = uniform_indices(ts.rows(), o.frames);
  Json rep;
  Json t = Json::array();
  for (std::size_t i : frames) t.push_back(round_sig(time[i], 9));
  rep["t"] = std::move(t);
  rep["bodies"] = Json::object();
  for (const std::string& b : ent.bodies) {
    const char* comps[] = {".x", ".y", ".z", ".roll", ".pitch", ".yaw"};
    std::vector<const std::vector<double>*> cs;
    for (const char* c : comps) cs.push_back(col(b + c));
    if (std::find(cs.begin(), cs.end(), nullptr) != cs.end()) continue;
    Json flat = Json::array();
    for (std::size_t i : frames) {
      for (const auto* s : cs) flat.push_back(round_sig((*s)[i], 7));
    }
    rep["bodies"][b] = std::move(flat);
  }
  rep["wires"] = Json::object();
  for (const std::string& w : ent.wires) {
    const auto* tension = col(w + ".tension");
    const auto* slack = col(w + ".slack");
    Json x;
    Json tv = Json::array(), sv = Json::array();
    for (std::size_t i : frames) {
      tv.push_back(tension ? round_sig((*tension)[i], 5) : 0.0);
      sv.push_back(slack ? static_cast<int>((*slack)[i] > 0.5) : 0);
    }
    x["tension"] = std::move(tv);
    x["slack"] = std::move(sv);
    rep["wires"][w] = std::move(x);
  }
  j["replay"] = std::move(rep);

  Json ev = Json::array();
  for (std::size_t i = 0; i < r.events.size() && i < o.max_events; ++i) ev.push_back(r.events[i]);
  j["events"] = std::move(ev);
  j["events_total"] = r.events_total;
  j["events_marked"] = std::min(r.events.size(), o.max_events);
  j["events_kept"] = r.events.size();
  return j;
}

std::string page_html(const Results& r, const PageOptions& o) {
  const std::string tpl = read_asset(o.assets_dir, "template.html");
  std::string script = read_asset(o.assets_dir, "report.js");
  const std::string style = read_asset(o.assets_dir, "report.css");
  replace_all(script, "</script", "<\\/script");
  const Json d = page_data(r, o);
  std::string data = d.dump();
  // `<` only occurs inside JSON strings: escaped, no `</script` or `<!--` can end the block.
  replace_all(data, "<", "\\u003c");
  std::string title = d["title"].get<std::string>();
  replace_all(title, "&", "&amp;");
  replace_all(title, "<", "&lt;");
  return fill(tpl, {{"TITLE", title}, {"STYLE", style}, {"DATA", data}, {"SCRIPT", script}});
}

std::string find_assets() {
  auto ok = [](const fs::path& p) { return !p.empty() && fs::exists(p / "report.js") && fs::exists(p / "template.html"); };
  if (const char* env = std::getenv("SCN_REPORT_ASSETS"); env && *env) {
    if (ok(env)) return env;
    throw ReportError(std::string("SCN_REPORT_ASSETS=") + env + " has no report.js and template.html");
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "scn" / "report";
    if (ok(installed)) return installed.string();
  }
  if (ok(SCN_REPORT_BUILD_ASSETS)) return SCN_REPORT_BUILD_ASSETS;
  throw ReportError(std::string("the report page's scripts are not built (looked in $SCN_REPORT_ASSETS, "
                                "<prefix>/share/scn/report and ") +
                    SCN_REPORT_BUILD_ASSETS + "); run `bash scripts/setup.sh` (installs the npm packages) and rebuild `scn`");
}

}  // namespace scn::report
