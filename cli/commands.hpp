#pragma once
// Subcommands of `scn`, free of any command-line library: main.cpp parses the options.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace scn::cli {

using Overrides = std::vector<std::pair<std::string, std::string>>;

struct LintOptions {
  std::vector<std::string> files;
  bool json = false;
  bool werror = false;
  Overrides overrides;
  std::vector<std::string> plugin_path;  // --plugin-path, searched first
};
// Exit code: 0 clean (warnings allowed), 1 errors (or warnings with werror), 2 unreadable file.
int lint(const LintOptions& options, std::ostream& out, std::ostream& err);

struct PlanOptions {
  std::string file;
  bool json = false;
  std::string dot_file;
  Overrides overrides;
  std::vector<std::string> plugin_path;
};
// Exit code as for lint; the plan is printed only when the file has no errors.
int plan(const PlanOptions& options, std::ostream& out, std::ostream& err);

struct PluginsOptions {
  bool json = false;
  std::vector<std::string> plugin_path;
};
// Lists the plug-ins found: kinds, modules, settings, the file each came from.
// Exit code: 0, or 1 when a plug-in could not be loaded (the message says why).
int plugins(const PluginsOptions& options, std::ostream& out, std::ostream& err);

struct RunOptions {
  std::string file;
  std::string output_dir;          // -o; empty: results/<file stem>
  double record_interval = 0.1;    // --record [s]
  double until = 1e300;            // --until [s]
  bool quiet = false;
  bool hdf5 = false;               // --hdf5: also write timeseries.h5 (always when large)
  bool log_polls = false;          // --log-polls: every Δt poll in events.jsonl
  Overrides overrides;
  std::vector<std::string> plugin_path;
};
// Exit code: 0 run completed, 1 errors in the file or a failed run (results so far are
// kept), 2 could not run (unreadable file, results folder not writable: checked before
// t = 0), 128 + n stopped by signal n — SIGINT 130, SIGHUP 129, SIGTERM 143 (results kept).
int run(const RunOptions& options, std::ostream& out, std::ostream& err);

struct StaticsOptions {
  std::string file;
  bool json = false;
  Overrides overrides;
  std::vector<std::string> plugin_path;
};
// Solves and prints the static equilibrium `scn run` starts from (also with statics = off).
// Exit code: 0 balanced, 1 errors in the file or statics that do not balance, 2 unreadable.
int statics(const StaticsOptions& options, std::ostream& out, std::ostream& err);
struct ReportOptions {
  std::string dir;                 // results folder written by `scn run`
  std::string output;              // -o; empty: <dir>/report.html
  std::string vtk_dir;             // --vtk: also write a VTK series (.vtp + scene.pvd) there
  std::string scenario;            // --scenario: take the model and actor graph from this file
                                   // when the folder has no model.json
  std::size_t vtk_frames = 500;    // --vtk-frames
  std::string rows, cols;          // --rows, --cols: a sweep folder's operability table
  std::vector<std::string> plugin_path;
};
// A folder written by `scn sweep` gives its operability page instead (docs/sweep.md).
// Exit code: 0 written, 1 the folder (or the scenario) could not be read or is malformed.
int report(const ReportOptions& options, std::ostream& out, std::ostream& err);


// Splits "name=value"; false when there is no '='.
bool split_override(const std::string& text, std::pair<std::string, std::string>& out);

}  // namespace scn::cli
