// Reading a results folder: the time series (CSV + optional sidecar), summary, model,
// events; and the decimation used for plotting.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "scn/report/report.hpp"

namespace scn::report {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ReportError("cannot read " + p.string());
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

Json read_json(const fs::path& p, bool required) {
  if (!fs::exists(p)) {
    if (required) {
      throw ReportError(p.string() + ": not found; is " + p.parent_path().string() +
                        " a results folder written by `scn run`?");
    }
    return nullptr;
  }
  try {
    return Json::parse(read_text(p));
  } catch (const Json::parse_error& e) {
    throw ReportError(p.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// Unit of a column from its observable name, when no sidecar gives it.
std::string infer_unit(const std::string& name) {
  const auto dot = name.rfind('.');
  const std::string o = dot == std::string::npos ? name : name.substr(dot + 1);
  if (name == "time") return "s";
  if (o == "tension" || o == "force" || o == "hook_load" || o == "load") return "N";
  if (o == "length" || o == "span" || o == "x" || o == "y" || o == "z" || o == "position") return "m";
  if (o == "angle" || o == "q" || o == "roll" || o == "pitch" || o == "yaw") return "rad";
  if (o == "v" || o == "rate") return "rad/s";
  if (o == "torque" || o == "effort") return "N.m";
  if (o == "speed") return "m/s";
  return "";
}

double phase_index(std::string_view s) {
  static const char* const kPhases[] = {"READY", "WAIT", "ACT", "CHECK", "SEND", "END"};
  for (int i = 0; i < 6; ++i) {
    if (s == kPhases[i]) return i;
  }
  return kNaN;
}

}  // namespace

int TimeSeries::find(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].name == name) return static_cast<int>(c);
  }
  return -1;
}

int TimeSeries::find(std::initializer_list<const char*> names) const {
  for (const char* n : names) {
    const int c = find(std::string(n));
    if (c >= 0) return c;
  }
  return -1;
}

TimeSeries read_timeseries(const std::string& dir) {
  const fs::path csv = fs::path(dir) / "timeseries.csv";
  if (!fs::exists(csv)) throw ReportError(csv.string() + ": not found; run `scn run FILE -o " + dir + "` first");
  const std::string text = read_text(csv);
  TimeSeries ts;
  std::size_t pos = 0, line = 1;
  auto next_line = [&](std::string_view& out) {
    if (pos >= text.size()) return false;
    std::size_t e = text.find('\n', pos);
    if (e == std::string::npos) e = text.size();
    out = std::string_view(text).substr(pos, e - pos);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    pos = e + 1;
    return true;
  };
  std::string_view header;
  if (!next_line(header) || header.empty()) throw ReportError(csv.string() + ":1: empty file; expected a header line");
  for (std::size_t b = 0;;) {
    const std::size_t e = header.find(',', b);
    ts.columns.push_back(Column{std::string(header.substr(b, e - b)), ""});
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  if (ts.columns.front().name != "time") {
    throw ReportError(csv.string() + ":1:1: expected the first column to be 'time', got '" + ts.columns.front().name + "'");
  }
  ts.values.assign(ts.columns.size(), {});
  const std::size_t estimate = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  for (auto& v : ts.values) v.reserve(estimate);
  std::string_view row;
  while (next_line(row)) {
    ++line;
    if (row.empty()) continue;
    std::size_t b = 0;
    for (std::size_t c = 0; c < ts.columns.size(); ++c) {
      std::size_t e = row.find(',', b);
      if (e == std::string_view::npos) e = row.size();
      if (b > row.size() || (e == row.size() && c + 1 < ts.columns.size())) {
        throw ReportError(csv.string() + ":" + std::to_string(line) + ": expected " + std::to_string(ts.columns.size()) +
                          " fields, found " + std::to_string(c + 1));
      }
      const std::string_view f = row.substr(b, e - b);
      double x = kNaN;
      const auto r = std::from_chars(f.data(), f.data() + f.size(), x);
      if (r.ec != std::errc() || r.ptr != f.data() + f.size()) x = phase_index(f);
      ts.values[c].push_back(x);
      b = e + 1;
    }
  }
  // Units: the sidecar's when present (matched by name), else from the observable's name.
  const Json side = read_json(fs::path(dir) / "timeseries.json", false);
  for (Column& col : ts.columns) col.unit = infer_unit(col.name);
  if (side.is_object() && side.contains("columns") && side["columns"].is_array()) {
    for (const Json& c : side["columns"]) {
      if (!c.is_object() || !c.contains("name")) continue;
      const int i = ts.find(c["name"].get<std::string>());
      if (i >= 0 && c.contains("unit") && c["unit"].is_string()) ts.columns[static_cast<std::size_t>(i)].unit = c["unit"];
    }
  }
  return ts;
}

Results read_results(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ReportError(dir + ": no such folder; expected a results folder written by `scn run`");
  Results r;
  r.dir = dir;
  r.summary = read_json(fs::path(dir) / "summary.json", true);
  if (!r.summary.is_object()) throw ReportError((fs::path(dir) / "summary.json").string() + ": expected a JSON object");
  r.series = read_timeseries(dir);
  r.model = read_json(fs::path(dir) / "model.json", false);
  r.timing = read_json(fs::path(dir) / "timing.json", false);
  r.events = Json::array();
  const fs::path ev = fs::path(dir) / "events.jsonl";
  if (fs::exists(ev)) {
    std::ifstream in(ev);
    std::string l;
    std::size_t n = 0;
    while (std::getline(in, l)) {
      ++n;
      if (l.empty()) continue;
      // A running action alternates ACT and CHECK every Δt: not an event worth a mark.
      if (l.find("\"from\":\"ACT\",\"to\":\"CHECK\"") != std::string::npos ||
          l.find("\"from\":\"CHECK\",\"to\":\"ACT\"") != std::string::npos) {
        ++r.events_total;
        continue;
      }
      ++r.events_total;
      try {
        r.events.push_back(Json::parse(l));
      } catch (const Json::parse_error& e) {
        throw ReportError(ev.string() + ":" + std::to_string(n) + ": not valid JSON (" + e.what() + ")");
      }
    }
  }
  return r;
}

std::vector<std::size_t> decimate_min_max(const std::vector<const std::vector<double>*>& series, std::size_t rows,
                                          std::size_t buckets) {
  std::vector<std::size_t> keep;
  if (rows == 0) return keep;
  if (buckets == 0 || rows <= 2 * buckets * std::max<std::size_t>(series.size(), 1) + 2) {
    keep.resize(rows);
    for (std::size_t i = 0; i < rows; ++i) keep[i] = i;
    return keep;
  }
  keep.reserve(2 * buckets * series.size() + 2);
  keep.push_back(0);
  for (std::size_t k = 0; k < buckets; ++k) {
    const std::size_t b = rows * k / buckets, e = rows * (k + 1) / buckets;
    const std::size_t first = keep.size();
    for (const std::vector<double>* s : series) {
      std::size_t imin = e, imax = e;
      for (std::size_t i = b; i < e; ++i) {
        const double x = (*s)[i];
        if (std::isnan(x)) continue;
        if (imin == e || x < (*s)[imin]) imin = i;
        if (imax == e || x > (*s)[imax]) imax = i;
      }
      if (imin != e) keep.push_back(imin);
      if (imax != e) keep.push_back(imax);
    }
    std::sort(keep.begin() + static_cast<std::ptrdiff_t>(first), keep.end());
  }
  keep.push_back(rows - 1);
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  return keep;
}

std::vector<std::size_t> uniform_indices(std::size_t rows, std::size_t count) {
  std::vector<std::size_t> idx;
  if (rows == 0) return idx;
  if (rows <= count || count < 2) {
    for (std::size_t i = 0; i < rows; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t k = 0; k < count; ++k) idx.push_back((rows - 1) * k / (count - 1));
  idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
  return idx;
}

}  // namespace scn::report
