#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "plugin_support.hpp"
#include "scn/dsl/frontend.hpp"
#include "scn/dsl/text.hpp"

namespace scn::cli {

bool split_override(const std::string& text, std::pair<std::string, std::string>& out) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  out = {text.substr(0, eq), text.substr(eq + 1)};
  return true;
}

int lint(const LintOptions& options, std::ostream& out, std::ostream& err) {
  dsl::LoadOptions load;
  load.overrides = options.overrides;
  const auto plugins = load_plugins(options.plugin_path);
  print_report(plugins->report, err);
  load.manifests = &plugins->manifests;
  bool unreadable = false;
  std::size_t errors = 0, warnings = 0;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& path : options.files) {
    const dsl::LoadResult r = dsl::load_file(path, load);
    unreadable = unreadable || r.unreadable;
    errors += r.diagnostics.error_count();
    warnings += r.diagnostics.warning_count();
    if (options.json) {
      auto j = nlohmann::ordered_json::parse(dsl::format_json(r.sources, r.diagnostics.all()));
      for (auto& d : j["diagnostics"])
        if (d["file"] == "") d["file"] = path;
      files.push_back({{"file", path}, {"readable", !r.unreadable}, {"diagnostics", j["diagnostics"]}});
    } else {
      for (const auto& d : r.diagnostics.all()) {
        if (r.unreadable) err << "scn: error: " << d.message << " [" << d.code << "]\n";
        else out << dsl::format_text(r.sources, d);
      }
    }
  }
  if (options.json) {
    nlohmann::ordered_json root;
    root["files"] = files;
    root["errors"] = errors;
    root["warnings"] = warnings;
    out << dsl::json_text(root) << "\n";
  } else if (errors + warnings > 0) {
    out << errors << " error(s), " << warnings << " warning(s)\n";
  }
  if (unreadable) return 2;
  // A plug-in that failed to load (a kind registered twice, another ABI) is an error too.
  if (errors > 0 || !plugins->report.ok() || (options.werror && warnings > 0)) return 1;
  return 0;
}

}  // namespace scn::cli
