// scn statics: load and compile a scenario, solve the static equilibrium before the dynamics
// (as `scn run` does first) and print it: method, residual, wire tensions, contact loads.
#include <iostream>

#include "commands.hpp"
#include "plugin_support.hpp"
#include "scn/dsl/frontend.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/runtime/simulation.hpp"

namespace scn::cli {

int statics(const StaticsOptions& o, std::ostream& out, std::ostream& err) {
  auto plugins = load_plugins(o.plugin_path);
  print_report(plugins->report, err);

  dsl::LoadResult loaded;
  if (const int code = load_checked(o.file, o.overrides, *plugins, "solved", err, loaded)) return code;
  loaded.doc.model.init.statics = true;  // `statics = off` skips it in a run, not here

  const runtime::Factories f = factories_of(plugins->registry);

  auto print = [&](const runtime::StaticsReport& rep) {
    if (o.json) out << runtime::statics_json(rep, 2) << "\n";
    else out << o.file << ": " << runtime::statics_text(rep);
  };
  try {
    runtime::Simulation sim(runtime::compile(loaded.doc, &loaded.sources, plugins->manifests), f);
    print(sim.statics());
    return 0;
  } catch (const runtime::StaticsError& e) {
    print(e.report());
    err << "scn: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "scn: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace scn::cli
