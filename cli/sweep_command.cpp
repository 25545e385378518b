// scn sweep: expand the sweep into cases, run each incomplete case as `scn run` in its own
// process (locally -j at a time; under MPI the incomplete cases round-robin over the ranks),
// record each finished case with a completion marker, rebuild the aggregate.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "plugin_support.hpp"
#include "scn/dsl/frontend.hpp"
#include "sweep/mpi.hpp"
#include "sweep/pool.hpp"
#include "sweep/sweep.hpp"
#include "sweep/sweep_command.hpp"

namespace scn::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::atomic<bool> g_stop{false};
extern "C" void on_sweep_stop_signal(int) { g_stop.store(true); }

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

// The first error line of a case's log, else its last line.
std::string log_reason(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find("error:") != std::string::npos) return line;
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

bool case_complete(const fs::path& case_dir) {
  const json m = read_json(case_dir / "case.json");
  return m.is_object() && m.contains("status") && m["status"].is_string();
}

// The stored definition: everything that decides the cases' results.
json definition_json(const std::string& scenario, const std::string& scenario_text, const SweepOptions& o,
                     const sweep::Definition& def, const std::vector<sweep::Case>& cases) {
  json j;
  j["format"] = 1;
  j["scenario"] = scenario;
  j["scenario_hash"] = sweep::hash_text(scenario_text);
  json run;
  json fixed = json::object();
  for (const auto& [k, v] : def.fixed) fixed[k] = v;
  run["set"] = fixed;
  run["until"] = o.until;
  run["record"] = o.record;
  run["hdf5"] = o.hdf5;
  run["plugin_path"] = o.plugin_path;
  j["run"] = run;
  json spec;
  json axes = json::array();
  for (const auto& a : def.axes) axes.push_back({{"param", a.param}, {"from", a.origin}, {"values", a.values}});
  spec["axes"] = axes;
  json mc = json::array();
  for (const auto& d : def.mc) mc.push_back({{"param", d.param}, {"from", d.origin}});
  spec["mc"] = mc;
  spec["samples"] = def.samples;
  spec["seed"] = def.seed;
  spec["paired"] = def.paired;
  j["definition"] = spec;
  json cs = json::array();
  for (const auto& c : cases) {
    json p = json::object();
    for (const auto& [k, v] : c.params) p[k] = v;
    cs.push_back({{"id", c.id}, {"params", p}});
  }
  j["cases"] = cs;
  return j;
}

// The first difference between two stored definitions, in words; "" when they agree.
std::string difference(const json& old_def, const json& new_def) {
  for (const char* k : {"format", "scenario", "scenario_hash", "run"}) {
    if (!old_def.contains(k) || old_def[k] != new_def[k]) {
      if (std::string(k) == "scenario_hash") return "the scenario file has changed since the sweep started";
      return std::string("its ") + k + " differs (was " + (old_def.contains(k) ? old_def[k].dump() : "missing") +
             ", now " + new_def[k].dump() + ")";
    }
  }
  const json& a = old_def.contains("cases") ? old_def["cases"] : json::array();
  const json& b = new_def["cases"];
  if (a.size() != b.size())
    return "it has " + std::to_string(a.size()) + " cases, this command gives " + std::to_string(b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return "case " + b[i].value("id", "") + " was " + a[i].dump() + ", now " + b[i].dump();
  return "";
}

std::string signal_name(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);  // "ABRT"
  const char* s = ::strsignal(sig);
  return "killed by signal " + (abbrev ? "SIG" + std::string(abbrev) : std::to_string(sig)) +
         (s ? std::string(" (") + s + ")" : std::string());
}

}  // namespace

int sweep(const SweepOptions& o, std::ostream& out, std::ostream& err) {
  const sweep::mpi::World world = sweep::mpi::start();
  if (!world.active && sweep::mpi::launched() && !sweep::mpi::available()) {
    err << "scn: error: started by an MPI launcher, but this scn was built without MPI; every rank would run the "
           "whole sweep (install libopenmpi-dev, rebuild, or run `scn sweep` without mpirun)\n";
    return 2;
  }
  const bool root = world.rank == 0;
  auto fail_all = [&](int code) {
    sweep::mpi::finish();
    return code;
  };
  // Input errors are found by every rank alike (same files, same options); rank 0 reports.
  std::ostringstream quiet_err;
  std::ostream& e = root ? err : quiet_err;

  for (const auto* t : {&o.until, &o.record}) {
    double s = 0;
    std::string why;
    if (!t->empty() && !dsl::parse_duration(*t, s, why)) {
      e << "scn: error: " << (t == &o.until ? "--until" : "--record") << ": " << why << "\n";
      return fail_all(2);
    }
  }
  std::error_code ec;
  const fs::path scenario = fs::weakly_canonical(fs::absolute(o.file), ec);
  std::string scenario_text;
  {
    std::ifstream in(scenario);
    if (!in) {
      e << "scn: error: cannot read the scenario '" << o.file << "'\n";
      return fail_all(2);
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    scenario_text = ss.str();
  }

  auto plugins = load_plugins(o.plugin_path);
  if (root) print_report(plugins->report, err);
  dsl::LoadOptions base;
  base.manifests = &plugins->manifests;
  {
    const dsl::LoadResult r = dsl::load_file(scenario.string(), base);
    if (r.diagnostics.error_count() > 0) {
      for (const auto& d : r.diagnostics.all()) e << dsl::format_text(r.sources, d);
      e << "scn: " << o.file << ": " << r.diagnostics.error_count() << " error(s); nothing was run (see `scn lint "
        << o.file << "`)\n";
      return fail_all(1);
    }
  }
  const sweep::Evaluate evaluate = [&](const sweep::Overrides& overrides, std::map<std::string, double>& si) {
    dsl::LoadOptions lo = base;
    lo.overrides = overrides;
    lo.run_checks = false;
    const dsl::LoadResult r = dsl::load_file(scenario.string(), lo);
    std::string errors;
    for (const auto& d : r.diagnostics.all())
      if (d.severity == dsl::Severity::error) errors += (errors.empty() ? "" : "; ") + d.message + (d.hint.empty() ? "" : " (" + d.hint + ")");
    if (errors.empty())
      for (const auto& p : r.doc.parameters)
        if (p.overridden) si[p.name] = p.value;
    return errors;
  };

  sweep::Definition def;
  std::vector<sweep::Case> cases;
  try {
    if (!o.sweep_file.empty()) sweep::read_sweep_file(o.sweep_file, def);
    for (const auto& g : o.grids) def.axes.push_back(sweep::parse_grid(g, "--grid " + g));
    for (const auto& l : o.lists) def.axes.push_back(sweep::parse_list(l, "--list " + l));
    for (const auto& m : o.mcs) def.mc.push_back(sweep::parse_mc(m, "--mc " + m, ""));
    if (o.samples >= 0) def.samples = static_cast<std::size_t>(o.samples);
    if (o.seed >= 0) def.seed = static_cast<std::uint64_t>(o.seed);
    def.paired = def.paired || o.paired;
    for (const auto& s : o.sets) {
      std::pair<std::string, std::string> kv;
      if (!split_override(s, kv)) throw sweep::SweepError("--set expects name=value, got '" + s + "'");
      def.fixed.push_back(kv);
    }
    cases = sweep::expand(def, evaluate);
  } catch (const sweep::SweepError& x) {
    e << "scn: error: " << x.what() << "\n";
    return fail_all(2);
  }
  std::vector<std::string> param_names;
  for (const auto& [p, v] : cases.front().params) param_names.push_back(p);

  const fs::path dir = fs::absolute(o.output_dir);
  const json def_json = definition_json(scenario.string(), scenario_text, o, def, cases);

  // Rank 0 prepares the folder and finds the incomplete cases; the others learn them.
  int status = 0;
  std::vector<std::uint32_t> todo;
  if (root) {
    try {
      fs::create_directories(dir / "cases");
      const fs::path def_path = dir / "sweep.def.json";
      if (fs::exists(def_path)) {
        const json old_def = read_json(def_path);
        const std::string diff = old_def.is_object() ? difference(old_def, def_json) : "it cannot be read";
        if (!diff.empty()) {
          err << "scn: error: " << o.output_dir << " holds another sweep (" << def_path.string() << "): " << diff
              << ". Resume it with its own command, or choose another -o folder.\n";
          status = 1;
        }
      } else {
        sweep::write_atomically(def_path.string(), def_json.dump(2) + "\n");
      }
    } catch (const std::exception& x) {
      err << "scn: error: cannot prepare " << o.output_dir << ": " << x.what() << "\n";
      status = 2;
    }
    if (status == 0)
      for (std::uint32_t i = 0; i < cases.size(); ++i)
        if (!case_complete(dir / "cases" / cases[i].id)) todo.push_back(i);
  }
  sweep::mpi::broadcast(status);
  if (status != 0) return fail_all(status);
  sweep::mpi::broadcast(todo);

  // This process's share: round-robin over the incomplete cases.
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < todo.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(world.size)) == world.rank) mine.push_back(todo[k]);

  const std::string exe = self_exe();
  std::vector<sweep::Job> jobs;
  for (const std::size_t i : mine) {
    const fs::path cdir = dir / "cases" / cases[i].id;
    sweep::Job j;
    j.argv = {exe, "run", scenario.string(), "-o", cdir.string(), "-q"};
    for (const auto& [k, v] : def.fixed) j.argv.insert(j.argv.end(), {"--set", k + "=" + v});
    for (const auto& [k, v] : cases[i].params) j.argv.insert(j.argv.end(), {"--set", k + "=" + v});
    if (!o.until.empty()) j.argv.insert(j.argv.end(), {"--until", o.until});
    if (!o.record.empty()) j.argv.insert(j.argv.end(), {"--record", o.record});
    if (o.hdf5) j.argv.push_back("--hdf5");
    for (const auto& p : o.plugin_path) j.argv.insert(j.argv.end(), {"--plugin-path", p});
    j.log_path = (cdir / "run.log").string();
    jobs.push_back(std::move(j));
  }

  unsigned parallel = o.jobs;
  if (parallel == 0) parallel = world.active ? 1 : std::max(1u, std::thread::hardware_concurrency());
  const bool progress = root && !o.quiet && isatty(STDERR_FILENO);
  std::size_t finished = 0, failed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto show = [&](std::size_t running) {
    if (!progress) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char buf[200];
    const double left = finished > 0 ? s / static_cast<double>(finished) * static_cast<double>(jobs.size() - finished) : 0;
    std::snprintf(buf, sizeof buf, "\r%ssweep: %zu/%zu cases run, %zu running, %zu failed, %.0f s%s%.0f s left   ",
                  world.active ? ("rank 0 of " + std::to_string(world.size) + ": ").c_str() : "", finished, jobs.size(),
                  running, failed, s, finished > 0 ? ", about " : "", finished > 0 ? left : 0.0);
    err << buf << std::flush;
  };

  struct sigaction sa {};
  sa.sa_handler = on_sweep_stop_signal;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  std::string write_error;
  const auto prepare = [&](std::size_t k) {
    const fs::path cdir = dir / "cases" / cases[mine[k]].id;
    std::error_code rm;
    fs::remove_all(cdir, rm);  // an incomplete case starts afresh
    fs::create_directories(cdir, rm);
    return !rm;
  };
  const auto done = [&](std::size_t k, int wstatus) {
    const sweep::Case& c = cases[mine[k]];
    const fs::path cdir = dir / "cases" / c.id;
    json m;
    m["id"] = c.id;
    json p = json::object();
    for (const auto& [n, v] : c.params) p[n] = v;
    m["params"] = p;
    std::string st, reason;
    int code = 0;
    if (wstatus == -1) {
      st = "error";
      reason = "could not start a process";
      code = -1;
    } else if (WIFEXITED(wstatus)) {
      code = WEXITSTATUS(wstatus);
      if (code == 0) {
        st = "ok";
      } else if (code == 130) {
        return;  // interrupted: not complete
      } else {
        const json s = read_json(cdir / "summary.json");
        if (s.is_object() && s.contains("ok") && s["ok"] == false) {
          st = "failed";
          reason = s.contains("error") && s["error"].is_string() ? s["error"].get<std::string>() : "the run failed";
        } else {
          st = "error";
          reason = code == 127 ? "could not start " + exe : log_reason((cdir / "run.log").string());
        }
      }
    } else if (WIFSIGNALED(wstatus)) {
      const int sig = WTERMSIG(wstatus);
      if (sig == SIGINT || sig == SIGTERM || sig == SIGKILL || sig == SIGHUP) return;  // stopped from outside
      st = "crashed";
      reason = signal_name(sig);
      code = -sig;
    } else {
      return;
    }
    m["status"] = st;
    m["exit_status"] = code;
    m["reason"] = reason;
    try {
      sweep::write_atomically((cdir / "case.json").string(), m.dump(2) + "\n");  // the marker, last
    } catch (const std::exception& x) {
      write_error = x.what();
    }
    ++finished;
    if (st != "ok") ++failed;
  };
  const bool completed = sweep::run_jobs(jobs, parallel, g_stop, prepare, done, show);
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  if (progress) err << "\n";
  if (!write_error.empty()) err << "scn: error: " << write_error << "\n";

  (void)completed;  // the folder says what is complete: rank 0 counts below
  // Every rank's cases go into the aggregate: wait for all, then rank 0 writes it.
  sweep::mpi::barrier();
  int code = 0;
  if (root) {
    std::size_t incomplete = 0, bad = 0;
    for (const auto& c : cases) {
      const json m = read_json(dir / "cases" / c.id / "case.json");
      if (!(m.is_object() && m.contains("status") && m["status"].is_string())) ++incomplete;
      else if (m["status"] != "ok") ++bad;
    }
    try {
      out << "scn sweep " << o.file << ": " << sweep::write_aggregate(o.output_dir, cases, param_names);
    } catch (const std::exception& x) {
      err << "scn: error: " << x.what() << "\n";
      code = 1;
    }
    if (incomplete > 0) {
      out << "  " << incomplete << " case(s) not complete: run the same command again to finish them\n";
      code = 130;
    } else if (bad > 0 || !write_error.empty()) {
      code = code ? code : 1;
    }
  }
  sweep::mpi::broadcast(code);
  sweep::mpi::finish();
  return code;
}

}  // namespace scn::cli
