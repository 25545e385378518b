#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "plugin_support.hpp"
#include "scn/dsl/frontend.hpp"
#include "scn/dsl/plan.hpp"

namespace scn::cli {

int plan(const PlanOptions& options, std::ostream& out, std::ostream& err) {
  dsl::LoadOptions load;
  load.overrides = options.overrides;
  const auto plugins = load_plugins(options.plugin_path);
  print_report(plugins->report, err);
  if (!plugins->report.ok()) {
    err << "scn plan: a plug-in failed to load (above); no plan\n";
    return 1;
  }
  load.manifests = &plugins->manifests;
  const dsl::LoadResult r = dsl::load_file(options.file, load);
  if (r.unreadable) {
    err << "scn: error: cannot read file '" << options.file << "'\n";
    return 2;
  }
  for (const auto& d : r.diagnostics.all()) err << dsl::format_text(r.sources, d);
  if (r.diagnostics.error_count() > 0) {
    err << "scn plan: " << r.diagnostics.error_count() << " error(s); no plan\n";
    return 1;
  }
  const dsl::Plan p = dsl::make_plan(r.doc, plugins->manifests);
  out << (options.json ? dsl::plan_json(p) : dsl::plan_text(p));
  if (!options.dot_file.empty()) {
    std::ofstream dot(options.dot_file);
    if (!dot) {
      err << "scn: error: cannot write '" << options.dot_file << "'\n";
      return 2;
    }
    dot << dsl::plan_dot(r.doc, p);
  }
  return 0;
}

}  // namespace scn::cli
