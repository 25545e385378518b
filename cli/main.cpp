// scn: command-line front end. Only this file uses CLI11; subcommands live in their own
// files as plain functions (commands.hpp).
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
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
  run_cmd->add_option("--plugin-path", run.plugin_path, "a folder of plug-ins, searched first (repeatable)")->expected(1)->take_all();

  // Exit codes (docs/language.md): 0 ok, 1 the file has errors or the run failed, 2 could not
  // run (usage, unreadable file, unwritable folder), 128 + n stopped by signal n.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);  // prints help, version or the usage error
    return rc == 0 ? 0 : 2;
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
