// scn: command-line front end. Only this file uses CLI11; subcommands live in their own
// files as plain functions (commands.hpp).
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "sweep/sweep_command.hpp"
#include "scn/dsl/frontend.hpp"
#include "scn/dsl/text.hpp"

namespace {

bool parse_overrides(const std::vector<std::string>& sets, scn::cli::Overrides& out) {
  for (const auto& s : sets) {
    std::pair<std::string, std::string> kv;
    if (!scn::cli::split_override(s, kv)) {
      std::cerr << "scn: error: --set expects name=value, got '" << scn::dsl::valid_utf8(s) << "'\n";
      return false;
    }
    out.push_back(kv);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scn: event-based scenarios for multibody simulation of heavy lifting"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("scn ") + SCN_VERSION);

  scn::cli::LintOptions lint;
  std::vector<std::string> lint_sets;
  std::string lint_format = "text";
  auto* lint_cmd = app.add_subcommand("lint", "check .scn files without running them");
  lint_cmd->add_option("files", lint.files, "files to check")->required();
  lint_cmd->add_option("--format", lint_format, "text or json")->check(CLI::IsMember({"text", "json"}));
  lint_cmd->add_flag("--werror", lint.werror, "fail on warnings");
  lint_cmd->add_option("--set", lint_sets, "override a parameter: name=value")->expected(1)->take_all();
  lint_cmd->add_option("--plugin-path", lint.plugin_path, "a folder of plug-ins, searched first (repeatable)")->expected(1)->take_all();

  scn::cli::PlanOptions plan;
  std::vector<std::string> plan_sets;
  auto* plan_cmd = app.add_subcommand("plan", "dry run: start, duration and end of each action");
  plan_cmd->add_option("file", plan.file, "scenario file")->required();
  plan_cmd->add_flag("--json", plan.json, "JSON output");
  plan_cmd->add_option("--dot", plan.dot_file, "write the actor graph for Graphviz");
  plan_cmd->add_option("--set", plan_sets, "override a parameter: name=value")->expected(1)->take_all();
  plan_cmd->add_option("--plugin-path", plan.plugin_path, "a folder of plug-ins, searched first (repeatable)")->expected(1)->take_all();

  scn::cli::PluginsOptions plugins;
  auto* plugins_cmd = app.add_subcommand("plugins", "list the actor kinds and force modules the plug-ins provide");
  plugins_cmd->add_flag("--json", plugins.json, "JSON output");
  plugins_cmd->add_option("--plugin-path", plugins.plugin_path, "a folder of plug-ins, searched first (repeatable)")->expected(1)->take_all();

  scn::cli::RunOptions run;
  std::vector<std::string> run_sets;
  std::string run_until, run_record = "0.1 s";
  auto* run_cmd = app.add_subcommand("run", "simulate a scenario and write its results");
  run_cmd->add_option("file", run.file, "scenario file")->required();
  run_cmd->add_option("-o,--output", run.output_dir, "results folder (default: results/<file name>)");
  run_cmd->add_option("--set", run_sets, "override a parameter: name=value")->expected(1)->take_all();
  run_cmd->add_option("--until", run_until, "end time, e.g. 600, 10 min, 2 h");
  run_cmd->add_option("--record", run_record, "sampling interval of timeseries.csv (default 0.1 s)");
  run_cmd->add_flag("-q,--quiet", run.quiet, "no progress line");
  run_cmd->add_flag("--hdf5", run.hdf5, "also write timeseries.h5 (written anyway above a million values)");
  run_cmd->add_flag("--log-polls", run.log_polls, "also log every actor poll (ACT/CHECK) in events.jsonl");
  run_cmd->add_option("--plugin-path", run.plugin_path, "a folder of plug-ins, searched first (repeatable)")->expected(1)->take_all();

  scn::cli::SweepOptions sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "run many cases of a scenario (grids, lists, Monte Carlo; -j or MPI)");
  sweep_cmd->add_option("file", sweep.file, "scenario file")->required();
  sweep_cmd->add_option("-o,--output", sweep.output_dir, "sweep folder (cases/<id>/, sweep.csv, sweep.json)")->required();
  sweep_cmd->add_option("--grid", sweep.grids, "name=first:last:count[unit], e.g. hoist_rate=1:4:4m/min");
  sweep_cmd->add_option("--list", sweep.lists, "name=v1,v2,..., e.g. mass=700t,800t,900t");
  sweep_cmd->add_option("--mc", sweep.mcs, "name=normal(mean,sd) | uniform(low,high) | table(file)");
  sweep_cmd->add_option("--samples", sweep.samples, "number of Monte Carlo cases")->check(CLI::NonNegativeNumber);
  sweep_cmd->add_option("--seed", sweep.seed, "seed of the Monte Carlo draws (default 1)")->check(CLI::NonNegativeNumber);
  sweep_cmd->add_flag("--paired", sweep.paired, "zip the variations instead of the full factorial");
  sweep_cmd->add_option("--sweep", sweep.sweep_file, "a sweep file (docs/sweep.md)");
  sweep_cmd->add_option("-j,--jobs", sweep.jobs, "processes at a time (default: the cores; 1 per MPI rank)");
  sweep_cmd->add_option("--set", sweep.sets, "override a parameter in every case: name=value");
  sweep_cmd->add_option("--until", sweep.until, "end time of every case, e.g. 600, 10 min");
  sweep_cmd->add_option("--record", sweep.record, "sampling interval of each case's timeseries.csv");
  sweep_cmd->add_flag("--hdf5", sweep.hdf5, "each case also writes timeseries.h5");
  sweep_cmd->add_flag("-q,--quiet", sweep.quiet, "no progress line");
  sweep_cmd->add_option("--plugin-path", sweep.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  scn::cli::StaticsOptions statics;
  std::vector<std::string> statics_sets;
  auto* statics_cmd = app.add_subcommand("statics", "solve and print the static equilibrium a run starts from");
  statics_cmd->add_option("file", statics.file, "scenario file")->required();
  statics_cmd->add_flag("--json", statics.json, "JSON output");
  statics_cmd->add_option("--set", statics_sets, "override a parameter: name=value");
  statics_cmd->add_option("--plugin-path", statics.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  scn::cli::ReportOptions report;
  auto* report_cmd = app.add_subcommand("report", "turn a results folder into one offline HTML page (and a VTK series)");
  report_cmd->add_option("dir", report.dir, "results folder written by `scn run` (or `scn sweep`)")->required();
  report_cmd->add_option("-o,--output", report.output, "HTML file (default: DIR/report.html)");
  report_cmd->add_option("--vtk", report.vtk_dir, "also write a VTK series of bodies and wires for ParaView here");
  report_cmd->add_option("--vtk-frames", report.vtk_frames, "frames of the VTK series at most (default 500)");
  report_cmd->add_option("--scenario", report.scenario, "scenario file for the shapes and the actor graph when DIR has no model.json");
  report_cmd->add_option("--rows", report.rows, "a sweep folder: the operability table's row parameter (default: the first)");
  report_cmd->add_option("--cols", report.cols, "a sweep folder: its column parameter (default: the second)");
  report_cmd->add_option("--plugin-path", report.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  // Exit codes (docs/language.md): 0 ok, 1 the file has errors or the run failed, 2 could not
  // run (usage, unreadable file, unwritable folder), 128 + n stopped by signal n.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help, version or the usage error
    return rc == 0 ? 0 : 2;
  }

  if (*report_cmd) return scn::cli::report(report, std::cout, std::cerr);
  if (*sweep_cmd) return scn::cli::sweep(sweep, std::cout, std::cerr);
  if (*statics_cmd) {
    if (!parse_overrides(statics_sets, statics.overrides)) return 2;
    return scn::cli::statics(statics, std::cout, std::cerr);
  }

  if (*run_cmd) {
    if (!parse_overrides(run_sets, run.overrides)) return 2;
    std::string why;
    if (!run_until.empty() && !scn::dsl::parse_duration(run_until, run.until, why)) {
      std::cerr << "scn: error: --until '" << scn::dsl::valid_utf8(run_until) << "': " << why
                << " (a time such as 600 s, 10 min or 2 h)\n";
      return 2;
    }
    if (!scn::dsl::parse_duration(run_record, run.record_interval, why)) {
      std::cerr << "scn: error: --record '" << scn::dsl::valid_utf8(run_record) << "': " << why
                << " (a time such as 0.1 s or 1 min)\n";
      return 2;
    }
    if (run.output_dir.empty()) {
      std::string stem = run.file.substr(run.file.find_last_of('/') + 1);
      stem = stem.substr(0, stem.find_last_of('.'));
      run.output_dir = "results/" + stem;
    }
    return scn::cli::run(run, std::cout, std::cerr);
  }

  if (*lint_cmd) {
    lint.json = lint_format == "json";
    if (!parse_overrides(lint_sets, lint.overrides)) return 2;
    return scn::cli::lint(lint, std::cout, std::cerr);
  }
  if (*plan_cmd) {
    if (!parse_overrides(plan_sets, plan.overrides)) return 2;
    return scn::cli::plan(plan, std::cout, std::cerr);
  }
  if (*plugins_cmd) return scn::cli::plugins(plugins, std::cout, std::cerr);
  return 0;
}
