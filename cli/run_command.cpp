// scn run: load, check and compile a scenario, simulate it, write the results folder.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

#include "commands.hpp"
#include "plugin_support.hpp"
#include "scn/dsl/frontend.hpp"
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

// Creates the results folder and writes a small file into it, so that a folder that cannot
// be written (a regular file in the way, read-only, a full disk) is an error before t = 0.
bool probe_output(const std::string& dir, std::string& why) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    why = "'" + dir + "' exists and is not a folder";
    return false;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    why = "cannot create folder '" + dir + "': " + ec.message();
    return false;
  }
  const fs::path probe = fs::path(dir) / (".scn-write-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    why = "cannot write into '" + dir + "': " + std::strerror(errno);
    return false;
  }
  const std::string bytes(4096, '\n');
  const bool ok = ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size()) && ::fsync(fd) == 0;
  const int write_errno = errno;
  ::close(fd);
  fs::remove(probe, ec);
  if (!ok) {
    why = "cannot write into '" + dir + "': " + std::strerror(write_errno);
    return false;
  }
  return true;
}

std::string seconds_text(double s) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(s < 100 ? 3 : 1) << s;
  return os.str();
}

}  // namespace

int run(const RunOptions& o, std::ostream& out, std::ostream& err) {
  auto plugins = load_plugins(o.plugin_path);
  print_report(plugins->report, err);
  if (!plugins->report.ok()) {
    err << "scn: a plug-in failed to load (above); nothing was run (fix or remove it, see `scn plugins`)\n";
    return 1;
  }

  dsl::LoadOptions lo;
  lo.overrides = o.overrides;
  lo.manifests = &plugins->manifests;
  dsl::LoadResult loaded = dsl::load_file(o.file, lo);
  for (const auto& d : loaded.diagnostics.all()) err << dsl::format_text(loaded.sources, d);
  if (loaded.unreadable) return 2;
  if (loaded.diagnostics.error_count() > 0) {
    err << "scn: " << o.file << ": " << loaded.diagnostics.error_count()
        << " error(s); nothing was run (see `scn lint " << o.file << "`)\n";
    return 1;
  }
  if (std::string why; !o.output_dir.empty() && !probe_output(o.output_dir, why)) {
    err << "scn: error: " << why << "; nothing was run (choose another folder with -o)\n";
    return 2;
  }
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

  const plugin::Registry& reg = plugins->registry;
  runtime::Factories f;
  f.actor = [&reg](const std::string& kind, mbd::World& w, const plugin::Target& t, const plugin::Settings& s) {
    return reg.create_actor(kind, w, t, s);
  };
  f.force = [&reg](const std::string& kind, const mbd::World& w, const std::string& name, const plugin::Target& t,
                   const plugin::Settings& s, const plugin::Environment& e) { return reg.create_force(kind, w, name, t, s, e); };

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
    out << "  " << std::left << std::setw(12) << a.id << std::setw(15) << scenario::to_string(a.outcome) << std::right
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
  if (!o.output_dir.empty())
    out << "  results in " << o.output_dir << "/ (timeseries.csv + .json, events.jsonl, summary.json, timing.json)\n";
  if (!r.ok) {
    err << "scn: error: " << r.error << "\n";
    return 1;
  }
  if (r.end_reason.rfind("interrupted", 0) == 0) return 128 + (g_signal.load() ? g_signal.load() : SIGINT);
  return 0;
}

}  // namespace scn::cli
