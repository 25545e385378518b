#pragma once
// scn report: a results folder → one self-contained HTML page (verdict, plots with the
// actions' Gantt bars, actor graph, 3D replay) and a VTK series for ParaView; a sweep
// folder → its operability page.
// Input files and their shapes: docs/report.md.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace scn::report {

using Json = nlohmann::json;

/// Unreadable or malformed input; the message names the file (and line) and what to do.
class ReportError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Column {
  std::string name;  // observable name as written in the file (`J1.angle` or the older `J1.q`)
  std::string unit;  // SI unit from timeseries.json, or inferred from the name
};

/// The time series, column by column. Text columns (actor phases) hold the phase's index
/// (READY 0 … END 5) or NaN.
struct TimeSeries {
  std::vector<Column> columns;
  std::vector<std::vector<double>> values;  // values[c][row]
  [[nodiscard]] std::size_t rows() const { return values.empty() ? 0 : values[0].size(); }
  /// Index of the first of `names` present, or -1.
  [[nodiscard]] int find(std::initializer_list<const char*> names) const;
  [[nodiscard]] int find(const std::string& name) const;
};

/// Reads <dir>/timeseries.csv and, when present, the sidecar timeseries.json
/// ({"columns": [{"name", "unit"}]}).
TimeSeries read_timeseries(const std::string& dir);

struct Results {
  std::string dir;
  TimeSeries series;
  Json summary;   // summary.json (required)
  Json model;     // model.json, or null
  Json timing;    // timing.json, or null
  Json events;    // events.jsonl without the ACT↔CHECK steps of running actors: [{t, actor, from, to}]
  std::size_t events_total = 0;  // lines in events.jsonl
};

/// Reads a results folder; throws ReportError naming the file when summary.json or
/// timeseries.csv is missing or malformed.
Results read_results(const std::string& dir);

/// Indices (ascending, unique) of the samples to plot so that no peak is lost: the time
/// range is cut into `buckets` equal index ranges and, in each, the sample of the minimum
/// and of the maximum of every series is kept, plus the first and last sample. At most
/// 2·buckets·series + 2 indices; all indices when the series is shorter than that.
/// NaN values never win a bucket.
std::vector<std::size_t> decimate_min_max(const std::vector<const std::vector<double>*>& series, std::size_t rows,
                                          std::size_t buckets);

/// `count` indices spread evenly over [0, rows) including the first and last (all when rows ≤ count).
std::vector<std::size_t> uniform_indices(std::size_t rows, std::size_t count);

struct PageOptions {
  std::string assets_dir;       // folder with template.html, report.js, report.css (find_assets)
  std::size_t buckets = 2000;   // plot decimation buckets (about one per pixel column)
  std::size_t frames = 2000;    // 3D replay frames at most
  std::size_t max_events = 5000;  // event marks at most
  std::string title;            // empty: the folder name
};

/// The page's data (the JSON embedded in the HTML): exposed for the tests.
Json page_data(const Results& results, const PageOptions& options);
/// The complete HTML text: template with the bundled script, style and data inlined.
std::string page_html(const Results& results, const PageOptions& options);

/// Finds the page's assets: $SCN_REPORT_ASSETS, then <exe>/../share/scn/report, then the
/// build tree's folder configured by CMake. Throws ReportError saying how to install them.
std::string find_assets();

/// A folder written by `scn sweep` (it holds sweep.json)?
bool is_sweep_folder(const std::string& dir);
/// Reads <dir>/sweep.json (shape: docs/sweep.md); throws ReportError naming the file.
Json read_sweep(const std::string& dir);

struct SweepPageOptions {
  std::string rows, cols;  // the operability table's parameters (default: the first two)
  std::string title;       // empty: "sweep"
};
/// The sweep's page: counts, the operability table (pass/fail over rows × cols, each cell
/// gathering the cases of the other parameters: its smallest margin or largest tension),
/// histograms of each wire's maximum tension, of the margins and tilts, and the case list.
/// Static HTML with inline style and SVG. Throws ReportError for an unknown parameter.
std::string sweep_page_html(const Json& sweep, const SweepPageOptions& options);

struct VtkSummary {
  std::size_t frames = 0;
  std::string pvd;  // path of the .pvd index
};
/// Writes a VTK XML PolyData series: bodies_NNNNN.vtp (triangulated shapes in world
/// coordinates, cell data `body`), wires_NNNNN.vtp (one line per wire, cell data `tension`
/// [N] and `slack`), and scene.pvd indexing both by time (parts 0 and 1).
VtkSummary write_vtk(const Results& results, const std::string& out_dir, std::size_t max_frames);

}  // namespace scn::report
