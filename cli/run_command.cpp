// scn run: load, check and compile a scenario, simulate it, write the results folder.
#include <atomic>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <unistd.h>

#include "commands.hpp"
#include "plugin_support.hpp"
#include "scn/dsl/frontend.hpp"
#include "scn/io/files.hpp"
#include "scn/report/model_json.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/dsl/text.hpp"
#include "scn/runtime/simulation.hpp"

namespace scn::cli {

namespace {

std::atomic<int> g_signal{0};  // the signal that stops the run (0: none)

// SIGINT, SIGTERM and SIGHUP all stop the run cleanly: results so far are written and the
// summary names the signal. Lock-free atomics only (async-signal-safe).
extern "C" void on_stop_signal(int s) {
  g_signal.store(s);
}

std::string seconds_text(double s) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(s < 100 ? 3 : 1) << s;
  return os.str();
}

// The verdict table: one line per check, then the warnings.
void print_verdict(const runtime::Verdict& v, std::ostream& out) {
  if (v.checks.empty() && v.warnings.empty()) return;
  out << "  verdict: " << (v.checks.empty() ? "no checks declared" : v.status) << "\n";
  if (!v.checks.empty()) {
    out << "    " << std::left << std::setw(24) << "check" << std::setw(16) << "subject" << std::right << std::setw(13)
        << "value" << std::setw(13) << "limit" << "  " << std::left << std::setw(5) << "unit" << std::right
        << std::setw(9) << "margin" << std::setw(14) << "worst at [s]" << "  status\n";
    for (const auto& c : v.checks) {
      std::ostringstream margin;
      margin << std::fixed << std::setprecision(1) << 100 * c.margin << " %";
      out << "    " << std::left << std::setw(24) << c.name << std::setw(16) << c.subject << std::right
          << std::setprecision(6) << std::setw(13) << c.value << std::setw(13) << c.limit << "  " << std::left
          << std::setw(5) << c.unit << std::right << std::setw(9) << margin.str() << std::setw(14)
          << seconds_text(c.time_of_worst) << "  " << c.status << (c.window.empty() ? "" : "  (" + c.window + ")") << "\n";
    }
  }
  for (const auto& w : v.warnings)
    out << "    warning: " << w.subject << " at t = " << seconds_text(w.time) << " s: " << w.message << " [" << w.kind << "]\n";
}

}  // namespace

int run(const RunOptions& o, std::ostream& out, std::ostream& err) {
  auto plugins = load_plugins(o.plugin_path);
  print_report(plugins->report, err);
  if (!plugins->report.ok()) {
    err << "scn: a plug-in failed to load (above); nothing was run (fix or remove it, see `scn plugins`)\n";
    return 1;
  }

  dsl::LoadResult loaded;
  if (const int code = load_checked(o.file, o.overrides, *plugins, "run", err, loaded)) return code;
  if (!o.output_dir.empty()) {
    // A stream left as .partial with no summary: the earlier run was killed before it finished.
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path d(o.output_dir);
    if (!fs::exists(d / "summary.json", ec) &&
        (fs::exists(d / "timeseries.csv.partial", ec) || fs::exists(d / "events.jsonl.partial", ec)))
      err << "scn: note: '" << o.output_dir
          << "' holds the partial results of an earlier run that did not finish (killed or crashed); "
             "this run replaces them\n";
  }

  try {
    if (!o.output_dir.empty()) io::prepare_results_folder(o.output_dir);
  } catch (const io::WriteError& e) {
    err << "scn: error: " << e.what() << "; nothing was run (choose another folder with -o)\n";
    return 2;
  }

  const runtime::Factories f = factories_of(plugins->registry);

  std::unique_ptr<runtime::Simulation> sim;
  try {
    sim = std::make_unique<runtime::Simulation>(runtime::compile(loaded.doc, &loaded.sources, plugins->manifests), f);
  } catch (const std::exception& e) {
    err << "scn: error: " << e.what() << "\n";
    return 1;
  }

  runtime::RunOptions ro;
  ro.output_dir = o.output_dir;
  ro.record_interval = o.record_interval;
  ro.until = o.until;
  ro.progress = !o.quiet && isatty(STDERR_FILENO);
  ro.hdf5 = o.hdf5;
  ro.log_polls = o.log_polls;
  ro.interrupt = &g_signal;
  const int signals[] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction stop {}, previous[3];
  stop.sa_handler = on_stop_signal;
  sigemptyset(&stop.sa_mask);
  for (int k = 0; k < 3; ++k) sigaction(signals[k], &stop, &previous[k]);
  runtime::RunResult r;
  try {
    r = sim->run(ro);
  } catch (const std::exception& e) {
    for (int k = 0; k < 3; ++k) sigaction(signals[k], &previous[k], nullptr);
    err << "scn: error: " << dsl::valid_utf8(e.what()) << "\n";
    return 1;
  }
  for (int k = 0; k < 3; ++k) sigaction(signals[k], &previous[k], nullptr);
  // The model's shapes, wires and actor graph for `scn report`.
  if (!o.output_dir.empty()) {
    try {
      runtime::write_model_json(o.output_dir, runtime::describe_model(loaded.doc));
    } catch (const std::exception& e) {
      err << "scn: warning: model.json not written: " << e.what() << "\n";
    }
  }

  out << o.file << ": " << r.end_reason << " at t = " << seconds_text(r.end_time) << " s\n";
  out << "  " << std::left << std::setw(12) << "action" << std::setw(15) << "outcome" << std::right << std::setw(12)
      << "start [s]" << std::setw(12) << "end [s]" << "\n";
  for (const auto& a : r.actions) {
    out << "  " << std::left << std::setw(12) << a.id << std::setw(15) << a.outcome_text() << std::right
        << std::setw(12) << (a.start >= 0 ? seconds_text(a.start) : "-") << std::setw(12)
        << (a.end >= 0 ? seconds_text(a.end) : "-") << "\n";
  }
  for (const auto& w : r.wires) {
    out << "  wire " << w.name << ": max tension " << std::setprecision(6) << w.max_tension / 1e3 << " kN at t = "
        << seconds_text(w.time_of_max) << " s\n";
  }
  out << "  " << r.integrator_steps << " integrator steps, " << r.devs_transitions << " DEVS transitions, "
      << seconds_text(r.wall_seconds) << " s wall (" << std::setprecision(4)
      << (r.wall_seconds > 0 ? r.end_time / r.wall_seconds : 0.0) << "x real time)\n";
  print_verdict(r.verdict, out);
  if (!o.output_dir.empty())
    out << "  results in " << o.output_dir << "/ (timeseries.csv + .json, events.jsonl, summary.json, timing.json)\n";
  if (!r.ok) {
    err << "scn: error: " << r.error << "\n";
    return 1;
  }
  if (r.end_reason.rfind("interrupted", 0) == 0) return 128 + (g_signal.load() ? g_signal.load() : SIGINT);
  if (r.any_action_failed()) {
    for (const auto& a : r.actions) {
      for (const auto& d : a.drive_reports) {
        if (!d.failed) continue;
        err << "scn: action " << a.id << " failed: its drive exceeded " << d.what << " at t = " << seconds_text(d.time)
            << " s (" << std::setprecision(6) << d.value << " against " << d.capacity
            << " SI); the drive stopped and held (see summary.json)\n";
      }
    }
    return kExitCheckFailed;
  }
  return r.verdict.failed() ? kExitCheckFailed : 0;
}

}  // namespace scn::cli
