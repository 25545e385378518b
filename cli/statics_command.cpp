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

  dsl::LoadOptions lo;
  lo.overrides = o.overrides;
  lo.manifests = &plugins->manifests;
  dsl::LoadResult loaded = dsl::load_file(o.file, lo);
  for (const auto& d : loaded.diagnostics.all()) err << dsl::format_text(loaded.sources, d);
  if (loaded.unreadable) return 2;
  if (loaded.diagnostics.error_count() > 0) {
    err << "scn: " << o.file << ": " << loaded.diagnostics.error_count()
        << " error(s); nothing was solved (see `scn lint " << o.file << "`)\n";
    return 1;
  }
  loaded.doc.model.init.statics = true;  // `statics = off` skips it in a run, not here

  const plugin::Registry& reg = plugins->registry;
  runtime::Factories f;
  f.actor = [&reg](const std::string& kind, mbd::World& w, const plugin::Target& t, const plugin::Settings& s) {
    return reg.create_actor(kind, w, t, s);
  };
  f.force = [&reg](const std::string& kind, const mbd::World& w, const std::string& name, const plugin::Target& t,
                   const plugin::Settings& s, const plugin::Environment& e) { return reg.create_force(kind, w, name, t, s, e); };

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
