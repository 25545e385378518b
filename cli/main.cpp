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

  CLI11_PARSE(app, argc, argv);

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
