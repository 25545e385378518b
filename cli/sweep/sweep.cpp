// Sweep definition, expansion into cases, Monte Carlo draws and the aggregate (sweep.hpp).
#include "sweep.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

namespace scn::sweep {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Splits at top-level commas (not inside parentheses).
std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  int depth = 0;
  std::string cur;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

void split_assignment(const std::string& text, const std::string& origin, std::string& name, std::string& rest) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || trim(text.substr(0, eq)).empty())
    throw SweepError(origin + ": expected name=values, got '" + text + "'");
  name = trim(text.substr(0, eq));
  rest = trim(text.substr(eq + 1));
  if (rest.empty()) throw SweepError(origin + ": no values after '" + name + "='");
}

// A leading number and the unit text after it: "800t" → 800, "t"; "1.5 m/min" → 1.5, "m/min".
bool number_and_unit(const std::string& text, double& v, std::string& unit) {
  const std::string t = trim(text);
  const char* first = t.data();
  if (!t.empty() && t[0] == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, t.data() + t.size(), v);
  if (ec != std::errc() || !std::isfinite(v)) return false;
  unit = trim(std::string(ptr, t.data() + t.size()));
  return true;
}

std::string with_unit(double v, const std::string& unit) {
  return unit.empty() ? number_text(v) : number_text(v) + " " + unit;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double unit_interval(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double evaluate_one(const Evaluate& evaluate, const std::string& param, const std::string& text,
                    const std::string& origin) {
  std::map<std::string, double> si;
  const std::string error = evaluate({{param, text}}, si);
  if (!error.empty()) throw SweepError(origin + ": " + error);
  return si.at(param);
}

}  // namespace

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string hash_text(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return buf;
}

Axis parse_grid(const std::string& text, const std::string& origin) {
  Axis axis;
  axis.origin = origin;
  std::string rest;
  split_assignment(text, origin, axis.param, rest);
  const auto c1 = rest.find(':');
  const auto c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
  const std::string form = "expected first:last:count[unit], e.g. hoist_rate=1:4:4 m/min";
  if (c2 == std::string::npos) throw SweepError(origin + ": " + form);
  double a = 0, b = 0, n = 0;
  std::string ua, ub, unit;
  if (!number_and_unit(rest.substr(0, c1), a, ua) || !ua.empty() ||
      !number_and_unit(rest.substr(c1 + 1, c2 - c1 - 1), b, ub) || !ub.empty() ||
      !number_and_unit(rest.substr(c2 + 1), n, unit))
    throw SweepError(origin + ": " + form);
  if (n < 1 || n != std::floor(n) || n > 1e6) throw SweepError(origin + ": the count must be a whole number from 1, got " + number_text(n));
  const auto count = static_cast<std::size_t>(n);
  for (std::size_t i = 0; i < count; ++i) {
    const double v = i + 1 == count && count > 1 ? b : a + (b - a) * static_cast<double>(i) / static_cast<double>(count > 1 ? count - 1 : 1);
    axis.values.push_back(with_unit(v, unit));
  }
  return axis;
}

Axis parse_list(const std::string& text, const std::string& origin) {
  Axis axis;
  axis.origin = origin;
  std::string rest;
  split_assignment(text, origin, axis.param, rest);
  for (auto& v : split_commas(rest)) {
    if (v.empty()) throw SweepError(origin + ": an empty value in the list '" + rest + "'");
    axis.values.push_back(v);
  }
  return axis;
}

Distribution parse_mc(const std::string& text, const std::string& origin, const std::string& base_dir) {
  Distribution d;
  d.origin = origin;
  std::string rest;
  split_assignment(text, origin, d.param, rest);
  const auto open = rest.find('(');
  const std::string form = "expected normal(mean, sd), uniform(low, high) or table(file)";
  if (open == std::string::npos || rest.back() != ')') throw SweepError(origin + ": " + form + ", got '" + rest + "'");
  const std::string kind = trim(rest.substr(0, open));
  const std::vector<std::string> args = split_commas(rest.substr(open + 1, rest.size() - open - 2));
  if (kind == "normal" || kind == "uniform") {
    d.kind = kind == "normal" ? Distribution::Kind::normal : Distribution::Kind::uniform;
    if (args.size() != 2 || args[0].empty() || args[1].empty())
      throw SweepError(origin + ": " + kind + " takes two values, e.g. " + kind + (kind == "normal" ? "(800 t, 20 t)" : "(700 t, 900 t)"));
    double v = 0;
    std::string unit;
    if (!number_and_unit(args[0], v, unit))
      throw SweepError(origin + ": the first argument of " + kind + " must be a number with its unit, got '" + args[0] + "'");
    d.a = args[0];
    d.b = args[1];
  } else if (kind == "table") {
    d.kind = Distribution::Kind::table;
    if (args.size() != 1 || args[0].empty()) throw SweepError(origin + ": table takes one file name, e.g. table(hs.csv)");
    fs::path p = args[0];
    if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
    std::ifstream in(p);
    if (!in) throw SweepError(origin + ": cannot read the table file '" + p.string() + "'");
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::string where = p.string() + ":" + std::to_string(n);
      if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      line = trim(line);
      if (line.empty()) continue;
      const auto comma = line.rfind(',');
      if (comma == std::string::npos) throw SweepError(where + ": expected 'value, weight', got '" + line + "'");
      double w = 0;
      std::string tail;
      if (!number_and_unit(line.substr(comma + 1), w, tail) || !tail.empty() || w < 0)
        throw SweepError(where + ": the weight must be a number >= 0, got '" + trim(line.substr(comma + 1)) + "'");
      const std::string value = trim(line.substr(0, comma));
      if (value.empty()) throw SweepError(where + ": no value before the weight");
      d.table_values.push_back(value);
      d.table_weights.push_back(w);
    }
    double total = 0;
    for (double w : d.table_weights) total += w;
    if (d.table_values.empty() || !(total > 0)) throw SweepError(p.string() + ": the table has no value with a weight > 0");
  } else {
    throw SweepError(origin + ": unknown distribution '" + kind + "'; " + form);
  }
  return d;
}

void read_sweep_file(const std::string& path, Definition& def) {
  std::ifstream in(path);
  if (!in) throw SweepError("cannot read the sweep file '" + path + "'");
  const std::string base = fs::path(path).parent_path().string();
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = path + ":" + std::to_string(n);
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto sp = line.find_first_of(" \t");
    const std::string key = line.substr(0, sp);
    const std::string rest = sp == std::string::npos ? "" : trim(line.substr(sp));
    if (key == "grid") def.axes.push_back(parse_grid(rest, where));
    else if (key == "list") def.axes.push_back(parse_list(rest, where));
    else if (key == "mc") def.mc.push_back(parse_mc(rest, where, base));
    else if (key == "set") {
      std::string name, value;
      split_assignment(rest, where, name, value);
      def.fixed.emplace_back(name, value);
    } else if (key == "samples" || key == "seed") {
      double v = 0;
      std::string tail;
      if (!number_and_unit(rest, v, tail) || !tail.empty() || v < 0 || v != std::floor(v) || v > 1.8e19)
        throw SweepError(where + ": " + key + " needs a whole number >= 0, got '" + rest + "'");
      if (key == "samples") def.samples = static_cast<std::size_t>(v);
      else def.seed = static_cast<std::uint64_t>(v);
    } else if (key == "paired") {
      if (!rest.empty()) throw SweepError(where + ": 'paired' takes no value");
      def.paired = true;
    } else {
      throw SweepError(where + ": unknown keyword '" + key + "' (expected grid, list, mc, samples, seed, paired or set)");
    }
  }
}

Draws draw(const Distribution& d, std::uint64_t seed, std::size_t n, const Evaluate& evaluate) {
  Draws out;
  std::mt19937_64 g(splitmix64(seed ^ fnv1a(d.param)));
  if (d.kind == Distribution::Kind::table) {
    double total = 0;
    std::vector<double> cumulative;
    for (double w : d.table_weights) cumulative.push_back(total += w);
    std::vector<double> si;
    for (const auto& v : d.table_values) si.push_back(evaluate_one(evaluate, d.param, v, d.origin));
    for (std::size_t k = 0; k < n; ++k) {
      const double u = unit_interval(g) * total;
      auto i = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
      i = std::min(i, cumulative.size() - 1);
      while (d.table_weights[i] == 0 && i > 0) --i;  // never a zero-weight row
      out.texts.push_back(d.table_values[i]);
      out.si.push_back(si[i]);
    }
    return out;
  }
  double num = 0;
  std::string unit;
  number_and_unit(d.a, num, unit);
  const double a = evaluate_one(evaluate, d.param, d.a, d.origin);
  const double b = evaluate_one(evaluate, d.param, d.b, d.origin);
  const double factor = unit.empty() ? 1.0 : evaluate_one(evaluate, d.param, "1 " + unit, d.origin);
  if (!(factor != 0)) throw SweepError(d.origin + ": the unit '" + unit + "' has no scale");
  if (d.kind == Distribution::Kind::normal && b < 0) throw SweepError(d.origin + ": the standard deviation must be >= 0");
  if (d.kind == Distribution::Kind::uniform && b < a) throw SweepError(d.origin + ": uniform(low, high) needs low <= high");
  for (std::size_t k = 0; k < n; ++k) {
    double x = 0;
    if (d.kind == Distribution::Kind::uniform) {
      x = a + (b - a) * unit_interval(g);
    } else {
      const double u1 = unit_interval(g), u2 = unit_interval(g);
      x = a + b * std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    out.texts.push_back(with_unit(x / factor, unit));
    out.si.push_back(x);
  }
  return out;
}

std::vector<Case> expand(const Definition& def, const Evaluate& evaluate) {
  // Columns: each a set of parameters varied together, with one row per value.
  struct Column {
    std::vector<std::string> params, origins;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::vector<double>> si;  // empty: from the checks below
    std::string origin;
  };
  std::vector<Column> columns;
  std::set<std::string> varied;
  auto claim = [&](const std::string& p, const std::string& origin) {
    if (!varied.insert(p).second) throw SweepError(origin + ": parameter '" + p + "' is varied twice");
    for (const auto& f : def.fixed)
      if (f.first == p) throw SweepError(origin + ": parameter '" + p + "' is both varied and set with --set");
  };
  for (const auto& a : def.axes) {
    claim(a.param, a.origin);
    Column c;
    c.params = {a.param};
    c.origins = {a.origin};
    c.origin = a.origin;
    for (const auto& v : a.values) c.rows.push_back({v});
    columns.push_back(std::move(c));
  }
  if (!def.mc.empty()) {
    if (def.samples == 0) throw SweepError(def.mc.front().origin + ": Monte Carlo draws need --samples N (N >= 1)");
    Column c;
    c.origin = def.mc.front().origin;
    c.rows.assign(def.samples, {});
    c.si.assign(def.samples, {});
    for (const auto& d : def.mc) {
      claim(d.param, d.origin);
      c.params.push_back(d.param);
      c.origins.push_back(d.origin);
      const Draws dr = draw(d, def.seed, def.samples, evaluate);
      for (std::size_t k = 0; k < def.samples; ++k) {
        c.rows[k].push_back(dr.texts[k]);
        c.si[k].push_back(dr.si[k]);
      }
    }
    columns.push_back(std::move(c));
  } else if (def.samples > 0) {
    throw SweepError("--samples given without any --mc distribution");
  }
  if (columns.empty()) throw SweepError("nothing to vary: give --grid, --list, --mc or --sweep FILE");

  // Check every distinct grid/list value once, in rounds: round r sets the r-th distinct value
  // of each parameter (plus the fixed overrides), so that the rounds number the longest list.
  std::map<std::pair<std::string, std::string>, double> si_of;
  {
    std::vector<std::pair<std::string, std::vector<std::string>>> distinct;
    std::map<std::string, std::string> origin_of;
    for (const auto& c : columns) {
      if (!c.si.empty()) continue;
      std::vector<std::string> seen;
      for (const auto& r : c.rows)
        if (std::find(seen.begin(), seen.end(), r[0]) == seen.end()) seen.push_back(r[0]);
      distinct.emplace_back(c.params[0], seen);
      origin_of[c.params[0]] = c.origin;
    }
    std::size_t rounds = 1;
    for (const auto& d : distinct) rounds = std::max(rounds, d.second.size());
    for (std::size_t r = 0; r < rounds; ++r) {
      Overrides o = def.fixed;
      for (const auto& d : distinct)
        if (r < d.second.size()) o.emplace_back(d.first, d.second[r]);
      std::map<std::string, double> si;
      const std::string error = evaluate(o, si);
      if (!error.empty()) {
        // Name the option that brought the bad value.
        for (const auto& [p, v] : o) {
          std::map<std::string, double> one;
          const std::string e1 = evaluate({{p, v}}, one);
          if (!e1.empty()) {
            const auto it = origin_of.find(p);
            throw SweepError((it != origin_of.end() ? it->second : "--set " + p + "=" + v) + ": " + e1);
          }
        }
        throw SweepError(error);
      }
      for (const auto& d : distinct)
        if (r < d.second.size()) si_of[{d.first, d.second[r]}] = si.at(d.first);
    }
  }

  std::size_t total = 1;
  if (def.paired) {
    total = columns.front().rows.size();
    for (const auto& c : columns)
      if (c.rows.size() != total)
        throw SweepError("--paired needs axes of equal length: " + c.origin + " has " + std::to_string(c.rows.size()) +
                         ", " + columns.front().origin + " has " + std::to_string(total));
  } else {
    for (const auto& c : columns) {
      total *= c.rows.size();
      if (total > 10'000'000) throw SweepError("the sweep would have more than 10 000 000 cases");
    }
  }
  std::size_t width = 4;
  for (std::size_t t = 10000; t <= total; t *= 10) ++width;
  std::vector<Case> cases(total);
  for (std::size_t i = 0; i < total; ++i) {
    Case& k = cases[i];
    const std::string num = std::to_string(i + 1);
    k.id = std::string(width - num.size(), '0') + num;
    // Full factorial: the first axis varies slowest.
    std::size_t rest = i, stride = total;
    for (const auto& c : columns) {
      std::size_t row = 0;
      if (def.paired) {
        row = i;
      } else {
        stride /= c.rows.size();
        row = rest / stride;
        rest %= stride;
      }
      for (std::size_t p = 0; p < c.params.size(); ++p) {
        k.params.emplace_back(c.params[p], c.rows[row][p]);
        k.si[c.params[p]] = c.si.empty() ? si_of.at({c.params[p], c.rows[row][p]}) : c.si[row][p];
      }
    }
  }
  return cases;
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw SweepError("cannot write '" + tmp + "'");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w <= 0) {
      ::close(fd);
      throw SweepError("cannot write '" + tmp + "'");
    }
    done += static_cast<std::size_t>(w);
  }
  ::fsync(fd);
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw SweepError("cannot rename '" + tmp + "' to '" + path + "'");
}

namespace {

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

// A number given directly or as {"value": x} / {"max": x}.
const json* number_in(const json& j) {
  if (j.is_number()) return &j;
  if (j.is_object())
    for (const char* k : {"value", "max"})
      if (j.contains(k) && j[k].is_number()) return &j[k];
  return nullptr;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_number(const json& j) { return j.is_number() ? number_text(j.get<double>()) : ""; }

// A check of the verdict as the aggregate keeps it: name, subject, worst value, limit, unit,
// margin and the time of the worst value (from summary.json's verdict.checks[]).
json check_brief(const json& c) {
  json b;
  auto text = [&](const char* k) { return c.contains(k) && c[k].is_string() ? c[k] : json(""); };
  auto number = [&](const char* k) {
    const json* n = c.contains(k) ? number_in(c[k]) : nullptr;
    return n ? *n : json(nullptr);
  };
  b["name"] = text("name");
  b["subject"] = text("subject");
  b["value"] = number("value");
  b["limit"] = number("limit");
  b["unit"] = text("unit");
  b["margin"] = number("margin");
  b["time_of_worst"] = number("time_of_worst");
  if (c.contains("window") && c["window"].is_string()) b["window"] = c["window"];
  return b;
}

// "dynamic hook load GC1.hoist_u1: 3.1e+06 N against 2.94e+06 N (margin -5.4 %) at t = 812 s"
std::string check_text(const json& b) {
  std::string unit = b["unit"].get<std::string>();
  unit = unit.empty() || unit == "1" ? "" : " " + unit;
  std::string s = b["name"].get<std::string>() + " " + b["subject"].get<std::string>() + ": " + csv_number(b["value"]) + unit +
                  " against " + csv_number(b["limit"]) + unit;
  if (b["margin"].is_number()) s += " (margin " + number_text(std::round(1000 * b["margin"].get<double>()) / 10) + " %)";
  if (b["time_of_worst"].is_number()) s += " at t = " + number_text(b["time_of_worst"].get<double>()) + " s";
  return s;
}

}  // namespace

std::string write_aggregate(const std::string& dir, const std::vector<Case>& cases,
                            const std::vector<std::string>& param_names) {
  std::vector<std::string> wires;
  json rows = json::array();
  std::map<std::string, std::size_t> counts{{"ok", 0}, {"failed", 0}, {"error", 0}, {"crashed", 0}, {"incomplete", 0}};
  std::size_t passed = 0, verdict_fail = 0;
  const json* worst_tension = nullptr;
  const json* worst_margin = nullptr;
  for (const auto& c : cases) {
    const fs::path cdir = fs::path(dir) / "cases" / c.id;
    const json marker = read_json(cdir / "case.json");
    json row;
    row["id"] = c.id;
    json params = json::object(), si = json::object();
    for (const auto& [p, v] : c.params) {
      params[p] = v;
      si[p] = c.si.at(p);
    }
    row["params"] = params;
    row["si"] = si;
    const bool complete = marker.is_object() && marker.contains("status") && marker["status"].is_string();
    row["status"] = complete ? marker["status"] : json("incomplete");
    row["exit_status"] = complete && marker.contains("exit_status") ? marker["exit_status"] : json(nullptr);
    row["reason"] = complete && marker.contains("reason") ? marker["reason"] : json("");
    json summary = complete ? read_json(cdir / "summary.json") : json(nullptr);
    if (!summary.is_object()) summary = json::object();
    row["end_reason"] = summary.contains("end_reason") && summary["end_reason"].is_string() ? summary["end_reason"] : json("");
    // Verdict: "pass"/"fail", a bool, or an object with a result and a margin.
    json verdict = nullptr, margin = nullptr, tilt = nullptr, failing = json::array(), worst = nullptr;
    if (summary.contains("verdict")) {
      const json& v = summary["verdict"];
      auto from = [&](const json& x) {
        if (x.is_string()) {  // "PASS"/"FAIL"/"WARN" as scn run writes it, or lower case
          std::string t = x.get<std::string>();
          std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
          verdict = t;
        }
        else if (x.is_boolean()) verdict = x.get<bool>() ? "pass" : "fail";
      };
      from(v);
      if (v.is_object()) {
        for (const char* k : {"result", "status", "verdict", "pass", "passed", "ok"})
          if (verdict.is_null() && v.contains(k)) from(v[k]);
        if (v.contains("margin"))
          if (const json* m = number_in(v["margin"])) margin = *m;
        if (margin.is_null() && v.contains("checks") && v["checks"].is_array())  // the smallest check margin
          for (const auto& check : v["checks"])
            if (check.is_object() && check.contains("margin"))
              if (const json* m = number_in(check["margin"]); m && (margin.is_null() || m->get<double>() < margin.get<double>()))
                margin = *m;
        if (v.contains("max_tilt"))
          if (const json* t = number_in(v["max_tilt"])) tilt = *t;
        // The checks that failed and the tightest one, with their worst values.
        if (v.contains("checks") && v["checks"].is_array())
          for (const auto& check : v["checks"]) {
            if (!check.is_object()) continue;
            const json b = check_brief(check);
            if (check.contains("status") && check["status"] == "FAIL") failing.push_back(b);
            if (b["margin"].is_number() && (worst.is_null() || b["margin"].get<double>() < worst["margin"].get<double>()))
              worst = b;
          }
      }
    }
    if (summary.contains("max_tilt"))
      if (const json* t = number_in(summary["max_tilt"])) tilt = *t;
    if (tilt.is_null() && summary.contains("bodies") && summary["bodies"].is_array())
      for (const auto& b : summary["bodies"])
        if (b.is_object() && b.contains("max_tilt"))
          if (const json* t = number_in(b["max_tilt"]); t && (tilt.is_null() || t->get<double>() > tilt.get<double>())) tilt = *t;
    row["verdict"] = verdict;
    row["margin"] = margin;
    row["failing_checks"] = failing;
    row["worst_check"] = worst;
    row["max_tilt"] = tilt;
    json tension = json::object();
    json overall = nullptr;
    if (summary.contains("wires") && summary["wires"].is_array())
      for (const auto& w : summary["wires"]) {
        if (!w.is_object() || !w.contains("name") || !w["name"].is_string() || !w.contains("max_tension")) continue;
        const json* t = number_in(w["max_tension"]);
        if (!t) continue;
        const std::string name = w["name"];
        tension[name] = *t;
        if (std::find(wires.begin(), wires.end(), name) == wires.end()) wires.push_back(name);
        if (overall.is_null() || t->get<double>() > overall.get<double>()) overall = *t;
      }
    row["max_tension"] = tension;
    row["max_tension_overall"] = overall;
    const std::string status = row["status"];
    ++counts[status];
    const bool pass = status == "ok" && verdict != json("fail");
    row["passed"] = complete ? json(pass) : json(nullptr);
    if (pass) ++passed;
    if (status == "ok" && verdict == json("fail")) ++verdict_fail;
    rows.push_back(std::move(row));
  }
  for (const auto& r : rows) {
    if (r["max_tension_overall"].is_number() &&
        (!worst_tension || r["max_tension_overall"].get<double>() > (*worst_tension)["max_tension_overall"].get<double>()))
      worst_tension = &r;
    if (r["margin"].is_number() && (!worst_margin || r["margin"].get<double>() < (*worst_margin)["margin"].get<double>()))
      worst_margin = &r;
  }

  std::ostringstream csv;
  csv << "id";
  for (const auto& p : param_names) csv << "," << csv_field(p) << "," << csv_field(p + " [SI]");
  csv << ",status,exit_status,end_reason,verdict,margin,max_tilt";
  for (const auto& w : wires) csv << "," << csv_field("max_tension " + w + " [N]");
  csv << ",failing_checks,worst_check,reason\n";
  for (const auto& r : rows) {
    csv << r["id"].get<std::string>();
    for (const auto& p : param_names)
      csv << "," << csv_field(r["params"][p].get<std::string>()) << "," << number_text(r["si"][p].get<double>());
    csv << "," << r["status"].get<std::string>() << ","
        << (r["exit_status"].is_number() ? std::to_string(r["exit_status"].get<int>()) : "") << ","
        << csv_field(r["end_reason"].get<std::string>()) << ","
        << (r["verdict"].is_string() ? csv_field(r["verdict"].get<std::string>()) : "") << "," << csv_number(r["margin"])
        << "," << csv_number(r["max_tilt"]);
    for (const auto& w : wires) csv << "," << (r["max_tension"].contains(w) ? csv_number(r["max_tension"][w]) : "");
    std::string failing;
    for (const auto& b : r["failing_checks"]) failing += (failing.empty() ? "" : "; ") + check_text(b);
    csv << "," << (failing.empty() ? "" : csv_field(failing)) << ","
        << (r["worst_check"].is_null() ? "" : csv_field(check_text(r["worst_check"])));
    csv << "," << csv_field(r["reason"].is_string() ? r["reason"].get<std::string>() : "") << "\n";
  }

  json root;
  root["parameters"] = param_names;
  json values = json::object();
  for (const auto& p : param_names) {
    json list = json::array();
    std::vector<std::string> seen;
    for (const auto& c : cases)
      for (const auto& [q, v] : c.params)
        if (q == p && std::find(seen.begin(), seen.end(), v) == seen.end()) {
          seen.push_back(v);
          list.push_back({{"text", v}, {"si", c.si.at(p)}});
        }
    values[p] = list;
  }
  root["values"] = values;
  root["wires"] = wires;
  json cnt = json::object();
  cnt["cases"] = cases.size();
  for (const char* k : {"ok", "failed", "error", "crashed", "incomplete"}) cnt[k] = counts[k];
  cnt["passed"] = passed;
  cnt["verdict_fail"] = verdict_fail;
  root["counts"] = cnt;
  root["cases"] = rows;
  write_atomically((fs::path(dir) / "sweep.csv").string(), csv.str());
  write_atomically((fs::path(dir) / "sweep.json").string(), root.dump(2) + "\n");

  auto describe = [&](const json& r) {
    std::string s = r["id"].get<std::string>() + " (";
    bool first = true;
    for (const auto& p : param_names) {
      s += (first ? "" : ", ") + p + " = " + r["params"][p].get<std::string>();
      first = false;
    }
    return s + ")";
  };
  std::ostringstream out;
  const std::size_t failed = counts["failed"] + counts["error"] + counts["crashed"];
  out << cases.size() << " cases: " << passed << " passed, " << verdict_fail << " failed their verdict, " << failed
      << " runs failed, " << counts["incomplete"] << " not complete\n";
  if (worst_tension) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g kN", (*worst_tension)["max_tension_overall"].get<double>() / 1e3);
    out << "  worst max tension: " << buf << " in case " << describe(*worst_tension) << "\n";
  }
  if (worst_margin)
    out << "  smallest verdict margin: " << number_text((*worst_margin)["margin"].get<double>()) << " in case "
        << describe(*worst_margin) << "\n";
  std::size_t listed = 0;
  for (const auto& r : rows)
    if (r["status"] != "ok" && r["status"] != "incomplete" && ++listed <= 10)
      out << "  case " << describe(r) << ": " << r["status"].get<std::string>() << ": " << r["reason"].get<std::string>()
          << "\n";
  if (listed > 10) out << "  … and " << listed - 10 << " more failed runs (sweep.csv)\n";
  // The cases that ran and failed their verdict: which checks, and their worst values.
  std::size_t verdicts = 0;
  for (const auto& r : rows) {
    if (r["status"] != "ok" || r["verdict"] != json("fail") || ++verdicts > 10) continue;
    out << "  case " << describe(r) << ": verdict fail";
    const json& f = r["failing_checks"];
    for (std::size_t k = 0; k < f.size() && k < 3; ++k) out << (k == 0 ? ": " : "; ") << check_text(f[k]);
    if (f.size() > 3) out << "; and " << f.size() - 3 << " more checks";
    out << "\n";
  }
  if (verdicts > 10) out << "  … and " << verdicts - 10 << " more cases that failed their verdict (sweep.csv)\n";
  out << "  results in " << dir << "/ (sweep.csv, sweep.json, cases/<id>/)\n";
  return out.str();
}

}  // namespace scn::sweep
