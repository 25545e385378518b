// scn: command-line front end. Only this file uses CLI11; subcommands live in their own
// files as plain functions (commands.hpp).
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

namespace {

bool parse_overrides(const std::vector<std::string>& sets, scn::cli::Overrides& out) {
  for (const auto& s : sets) {
    std::pair<std::string, std::string> kv;
    if (!scn::cli::split_override(s, kv)) {
      std::cerr << "scn: error: --set expects name=value, got '" << s << "'\n";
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

  scn::cli::LintOptions lint;
  std::vector<std::string> lint_sets;
  std::string lint_format = "text";
  auto* lint_cmd = app.add_subcommand("lint", "check .scn files without running them");
  lint_cmd->add_option("files", lint.files, "files to check")->required();
  lint_cmd->add_option("--format", lint_format, "text or json")->check(CLI::IsMember({"text", "json"}));
  lint_cmd->add_flag("--werror", lint.werror, "fail on warnings");
  lint_cmd->add_option("--set", lint_sets, "override a parameter: name=value");
  lint_cmd->add_option("--plugin-path", lint.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  scn::cli::PlanOptions plan;
  std::vector<std::string> plan_sets;
  auto* plan_cmd = app.add_subcommand("plan", "dry run: start, duration and end of each action");
  plan_cmd->add_option("file", plan.file, "scenario file")->required();
  plan_cmd->add_flag("--json", plan.json, "JSON output");
  plan_cmd->add_option("--dot", plan.dot_file, "write the actor graph for Graphviz");
  plan_cmd->add_option("--set", plan_sets, "override a parameter: name=value");
  plan_cmd->add_option("--plugin-path", plan.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  scn::cli::PluginsOptions plugins;
  auto* plugins_cmd = app.add_subcommand("plugins", "list the actor kinds and force modules the plug-ins provide");
  plugins_cmd->add_flag("--json", plugins.json, "JSON output");
  plugins_cmd->add_option("--plugin-path", plugins.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  scn::cli::RunOptions run;
  std::vector<std::string> run_sets;
  std::string run_until, run_record = "0.1 s";
  auto* run_cmd = app.add_subcommand("run", "simulate a scenario and write its results");
  run_cmd->add_option("file", run.file, "scenario file")->required();
  run_cmd->add_option("-o,--output", run.output_dir, "results folder (default: results/<file name>)");
  run_cmd->add_option("--set", run_sets, "override a parameter: name=value");
  run_cmd->add_option("--until", run_until, "end time, e.g. 600, 10 min, 2 h");
  run_cmd->add_option("--record", run_record, "sampling interval of timeseries.csv (default 0.1 s)");
  run_cmd->add_flag("-q,--quiet", run.quiet, "no progress line");
  run_cmd->add_flag("--hdf5", run.hdf5, "also write timeseries.h5 (written anyway above a million values)");
  run_cmd->add_option("--plugin-path", run.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  scn::cli::ReportOptions report;
  auto* report_cmd = app.add_subcommand("report", "turn a results folder into one offline HTML page (and a VTK series)");
  report_cmd->add_option("dir", report.dir, "results folder written by `scn run`")->required();
  report_cmd->add_option("-o,--output", report.output, "HTML file (default: DIR/report.html)");
  report_cmd->add_option("--vtk", report.vtk_dir, "also write a VTK series of bodies and wires for ParaView here");
  report_cmd->add_option("--vtk-frames", report.vtk_frames, "frames of the VTK series at most (default 500)");
  report_cmd->add_option("--scenario", report.scenario, "scenario file for the shapes and the actor graph when DIR has no model.json");
  report_cmd->add_option("--plugin-path", report.plugin_path, "a folder of plug-ins, searched first (repeatable)");

  CLI11_PARSE(app, argc, argv);

  if (*report_cmd) return scn::cli::report(report, std::cout, std::cerr);

  if (*run_cmd) {
    if (!parse_overrides(run_sets, run.overrides)) return 2;
    if (!run_until.empty() && !scn::cli::parse_time(run_until, run.until)) {
      std::cerr << "scn: error: --until expects a time such as 600, 10 min or 2 h, got '" << run_until << "'\n";
      return 2;
    }
    if (!scn::cli::parse_time(run_record, run.record_interval)) {
      std::cerr << "scn: error: --record expects a time such as 0.1 s or 1 min, got '" << run_record << "'\n";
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
