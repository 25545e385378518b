// scn report on a sweep folder: the operability table over two parameters and the
// distributions of the worst values, as one static HTML page (inline style and SVG, no script).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "scn/report/report.hpp"

namespace scn::report {

namespace {

std::string escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string num(double v, int digits = 4) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// A force in N as kN or MN.
std::string force_text(double n) {
  return std::abs(n) >= 1e6 ? num(n / 1e6) + " MN" : num(n / 1e3) + " kN";
}

std::string text_of(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return num(v.get<double>(), 6);
  return v.dump();
}

const Json& member(const Json& o, const char* key) {
  static const Json null_json;
  return o.is_object() && o.contains(key) ? o[key] : null_json;
}

// A verdict check as the aggregate keeps it (sweep.json cases[].failing_checks[]): "block tilt
// Block: 4.1 deg against 3 deg at t = 812 s".
std::string check_text(const Json& c) {
  std::string unit = text_of(member(c, "unit"));
  unit = unit.empty() || unit == "1" ? "" : " " + unit;
  std::string s = text_of(member(c, "name")) + " " + text_of(member(c, "subject")) + ": " + text_of(member(c, "value")) + unit +
                  " against " + text_of(member(c, "limit")) + unit;
  if (const Json& t = member(c, "time_of_worst"); t.is_number()) s += " at t = " + num(t.get<double>(), 6) + " s";
  if (const Json& w = member(c, "window"); w.is_string()) s += " (" + w.get<std::string>() + ")";
  return s;
}

std::vector<std::string> value_texts(const Json& sweep, const std::string& param) {
  std::vector<std::string> out;
  for (const Json& v : member(member(sweep, "values"), param.c_str())) {
    const Json& t = member(v, "text");
    out.push_back(t.is_null() ? text_of(v) : text_of(t));
  }
  return out;
}

// The cell of several cases: pass when all passed, fail when one failed, open when one is
// not complete; the smallest margin and the largest tension among them.
struct Cell {
  int cases = 0, failed = 0, incomplete = 0;
  double margin = std::numeric_limits<double>::quiet_NaN();
  double tension = std::numeric_limits<double>::quiet_NaN();
  std::string ids;
  std::vector<std::string> checks;  // the names of the checks that failed in these cases
  void add(const Json& c) {
    ++cases;
    for (const Json& f : member(c, "failing_checks")) {
      const std::string n = text_of(member(f, "name"));
      if (std::find(checks.begin(), checks.end(), n) == checks.end()) checks.push_back(n);
    }
    const Json& p = member(c, "passed");
    if (p.is_null()) ++incomplete;
    else if (!p.get<bool>()) ++failed;
    if (const Json& m = member(c, "margin"); m.is_number())
      margin = std::isnan(margin) ? m.get<double>() : std::min(margin, m.get<double>());
    if (const Json& t = member(c, "max_tension_overall"); t.is_number())
      tension = std::isnan(tension) ? t.get<double>() : std::max(tension, t.get<double>());
    ids += (ids.empty() ? "" : " ") + text_of(member(c, "id")) +
           (member(c, "status") == Json("ok") ? "" : "(" + text_of(member(c, "status")) + ")");
  }
  [[nodiscard]] const char* state() const {
    if (cases == 0) return "none";
    if (failed > 0) return "fail";
    if (incomplete > 0) return "open";
    return "pass";
  }
};

std::string operability_table(const Json& sweep, const std::string& p, const std::string& q) {
  const std::vector<std::string> rows = value_texts(sweep, p);
  const std::vector<std::string> cols = q.empty() ? std::vector<std::string>{""} : value_texts(sweep, q);
  std::map<std::pair<std::string, std::string>, Cell> cells;
  for (const Json& c : member(sweep, "cases")) {
    const Json& params = member(c, "params");
    const std::string a = text_of(member(params, p.c_str()));
    const std::string b = q.empty() ? "" : text_of(member(params, q.c_str()));
    cells[{a, b}].add(c);
  }
  std::ostringstream h;
  h << "<table class=\"op\"><thead><tr><th>" << escape(p) << (q.empty() ? "" : " \\ " + escape(q)) << "</th>";
  for (const auto& b : cols) h << "<th>" << (q.empty() ? "result" : escape(b)) << "</th>";
  h << "</tr></thead><tbody>\n";
  for (const auto& a : rows) {
    h << "<tr><th>" << escape(a) << "</th>";
    for (const auto& b : cols) {
      const auto it = cells.find({a, b});
      const Cell cell = it == cells.end() ? Cell{} : it->second;
      h << "<td class=\"" << cell.state() << "\" title=\"cases " << escape(cell.ids) << "\">" << cell.state();
      if (!cell.checks.empty()) {
        std::string names;
        for (const auto& n : cell.checks) names += (names.empty() ? "" : ", ") + n;
        h << "<br><small>" << escape(names) << "</small>";
      }
      if (!std::isnan(cell.margin)) h << "<br><small>margin " << num(100 * cell.margin, 3) << " %</small>";
      else if (!std::isnan(cell.tension)) h << "<br><small>" << force_text(cell.tension) << "</small>";
      if (cell.cases > 1) h << "<br><small>" << cell.cases << " cases</small>";
      h << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</tbody></table>\n";
  return h.str();
}

// A histogram of `values` as an SVG bar chart with its range and count.
std::string histogram(const std::string& title, const std::vector<double>& values, const std::string& unit,
                      double scale) {
  std::ostringstream h;
  h << "<figure><figcaption>" << escape(title) << " (" << values.size() << " cases)</figcaption>";
  if (values.empty()) return h.str() + "<p>no completed case</p></figure>\n";
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = *lo_it, hi = *hi_it;
  const int bins = std::clamp(static_cast<int>(std::ceil(std::sqrt(values.size()))), 1, 30);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (const double v : values) {
    int k = hi > lo ? static_cast<int>((v - lo) / (hi - lo) * bins) : 0;
    count[static_cast<std::size_t>(std::clamp(k, 0, bins - 1))]++;
  }
  const int top = *std::max_element(count.begin(), count.end());
  const double W = 480, H = 160, left = 40, bottom = 30;
  h << "<svg width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H << "\">";
  const double bw = (W - left - 10) / bins;
  for (int k = 0; k < bins; ++k) {
    const double bh = (H - bottom - 10) * count[static_cast<std::size_t>(k)] / top;
    h << "<rect x=\"" << num(left + k * bw, 6) << "\" y=\"" << num(H - bottom - bh, 6) << "\" width=\"" << num(bw - 1, 6)
      << "\" height=\"" << num(bh, 6) << "\"><title>" << count[static_cast<std::size_t>(k)] << "</title></rect>";
  }
  h << "<line x1=\"" << left << "\" y1=\"" << H - bottom << "\" x2=\"" << W - 10 << "\" y2=\"" << H - bottom << "\"/>";
  h << "<text x=\"" << left << "\" y=\"" << H - 10 << "\">" << num(lo * scale) << " " << escape(unit) << "</text>";
  h << "<text x=\"" << W - 10 << "\" y=\"" << H - 10 << "\" text-anchor=\"end\">" << num(hi * scale) << " "
    << escape(unit) << "</text>";
  h << "<text x=\"" << left - 4 << "\" y=\"18\" text-anchor=\"end\">" << top << "</text>";
  h << "</svg></figure>\n";
  return h.str();
}

}  // namespace

bool is_sweep_folder(const std::string& dir) {
  std::ifstream f(dir + "/sweep.json");
  return static_cast<bool>(f);
}

Json read_sweep(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  std::ifstream f(path);
  if (!f) throw ReportError(path + ": cannot be read (is " + dir + " a folder written by `scn sweep`?)");
  try {
    Json j = Json::parse(f);
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array() || !j.contains("parameters"))
      throw ReportError(path + ": not a sweep aggregate (no \"parameters\" and \"cases\"); run `scn sweep` again");
    return j;
  } catch (const Json::parse_error& e) {
    throw ReportError(path + ": malformed JSON (" + e.what() + "); run the same `scn sweep` command again to rewrite it");
  }
}

std::string sweep_page_html(const Json& sweep, const SweepPageOptions& o) {
  std::vector<std::string> params;
  for (const Json& p : member(sweep, "parameters")) params.push_back(text_of(p));
  auto known = [&](const std::string& n) { return std::find(params.begin(), params.end(), n) != params.end(); };
  for (const std::string* n : {&o.rows, &o.cols})
    if (!n->empty() && !known(*n))
      throw ReportError("the sweep has no parameter '" + *n + "' (its parameters: " +
                        [&] {
                          std::string s;
                          for (const auto& p : params) s += (s.empty() ? "" : ", ") + p;
                          return s.empty() ? std::string("none") : s;
                        }() +
                        ")");
  std::string p = o.rows, q = o.cols;
  for (const auto& n : params) {
    if (p.empty() && n != q) p = n;
    else if (q.empty() && n != p) q = n;
  }

  std::ostringstream h;
  const std::string title = o.title.empty() ? "sweep" : o.title;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape(title)
    << " — operability</title>\n<style>"
       "body{font:14px system-ui,sans-serif;margin:1.5em;color:#222}"
       "table{border-collapse:collapse;margin:.5em 0 1.5em}th,td{border:1px solid #bbb;padding:.3em .6em;text-align:center}"
       "td.pass{background:#cfeecf}td.fail{background:#f6c6c6;font-weight:600}td.open{background:#eee;color:#777}"
       "td.none{background:#fff;color:#bbb}figure{display:inline-block;margin:0 1.5em 1em 0}"
       "svg rect{fill:#4a7bb7}svg line{stroke:#444}svg text{font-size:11px;fill:#333}"
       "table.cases td{text-align:left}</style></head><body>\n";
  h << "<h1>" << escape(title) << "</h1>\n";
  const Json& counts = member(sweep, "counts");
  h << "<p>";
  for (const char* k : {"cases", "passed", "verdict_fail", "failed", "crashed", "error", "incomplete"})
    if (const Json& v = member(counts, k); v.is_number()) h << "<b>" << text_of(v) << "</b> " << k << " &nbsp; ";
  h << "</p>\n";

  if (!p.empty()) {
    h << "<h2>Operability: " << escape(p) << (q.empty() ? "" : " × " + escape(q)) << "</h2>\n";
    if (params.size() > 2)
      h << "<p>Each cell gathers the cases of the other parameters: pass when all pass, the smallest margin.</p>\n";
    h << operability_table(sweep, p, q);
  }

  h << "<h2>Worst values</h2>\n";
  const Json& cases = member(sweep, "cases");
  for (const Json& w : member(sweep, "wires")) {
    std::vector<double> v;
    for (const Json& c : cases)
      if (const Json& t = member(member(c, "max_tension"), text_of(w).c_str()); t.is_number()) v.push_back(t.get<double>());
    const bool mega = !v.empty() && *std::max_element(v.begin(), v.end()) >= 1e6;
    h << histogram("maximum tension of " + text_of(w), v, mega ? "MN" : "kN", mega ? 1e-6 : 1e-3);
  }
  for (const auto& [key, label, unit, scale] :
       {std::tuple{"margin", "smallest verdict margin", "%", 100.0}, std::tuple{"max_tilt", "maximum tilt", "deg", 180.0 / M_PI}}) {
    std::vector<double> v;
    for (const Json& c : cases)
      if (const Json& m = member(c, key); m.is_number()) v.push_back(m.get<double>());
    if (!v.empty()) h << histogram(label, v, unit, scale);
  }

  h << "<h2>Cases</h2>\n<table class=\"cases\"><thead><tr><th>id</th>";
  for (const auto& n : params) h << "<th>" << escape(n) << "</th>";
  h << "<th>status</th><th>verdict</th><th>failing checks (worst value)</th><th>tightest check</th><th>max tension</th>"
       "<th>reason</th></tr></thead><tbody>\n";
  for (const Json& c : cases) {
    const Json& passed = member(c, "passed");
    h << "<tr><td class=\"" << (passed.is_null() ? "open" : passed.get<bool>() ? "pass" : "fail") << "\">"
      << escape(text_of(member(c, "id"))) << "</td>";
    for (const auto& n : params) h << "<td>" << escape(text_of(member(member(c, "params"), n.c_str()))) << "</td>";
    const Json& t = member(c, "max_tension_overall");
    std::string failing;
    for (const Json& f : member(c, "failing_checks")) failing += (failing.empty() ? "" : "<br>") + escape(check_text(f));
    const Json& worst = member(c, "worst_check");
    h << "<td>" << escape(text_of(member(c, "status"))) << "</td><td>" << escape(text_of(member(c, "verdict")))
      << "</td><td>" << failing << "</td><td>" << (worst.is_object() ? escape(check_text(worst)) : "") << "</td><td>"
      << (t.is_number() ? force_text(t.get<double>()) : "") << "</td><td>"
      << escape(text_of(member(c, "reason"))) << "</td></tr>\n";
  }
  h << "</tbody></table>\n</body></html>\n";
  return h.str();
}

}  // namespace scn::report
