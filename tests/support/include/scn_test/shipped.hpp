#pragma once
// The shipped plug-ins (actors, forces, marine), linked statically, as the CLI loads them:
// their registry, the language's manifests and the runtime's factories.
#include <fstream>
#include <string>

#include "scn/dsl/frontend.hpp"
#include "scn/dsl/manifests.hpp"
#include "scn/plugin/export.hpp"
#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/runtime/simulation.hpp"
#include "scn_test/scratch.hpp"

SCN_PLUGIN_DECLARE_STATIC(scn_actors);
SCN_PLUGIN_DECLARE_STATIC(scn_forces);
SCN_PLUGIN_DECLARE_STATIC(scn_marine);

namespace scn::test {

struct Shipped {
  plugin::Registry registry;
  dsl::ManifestRegistry manifests;

  Shipped() {
    registry.add_static("scn_actors", SCN_PLUGIN_STATIC_ENTRY(scn_actors));
    registry.add_static("scn_forces", SCN_PLUGIN_STATIC_ENTRY(scn_forces));
    registry.add_static("scn_marine", SCN_PLUGIN_STATIC_ENTRY(scn_marine));
    for (const auto& a : registry.actors()) manifests.add_actor(*a.manifest);
    for (const auto& f : registry.forces()) manifests.add_force(*f.manifest);
  }
  Shipped(const Shipped&) = delete;
  Shipped& operator=(const Shipped&) = delete;

  runtime::Factories factories() const {
    runtime::Factories f;
    f.actor = [this](const std::string& k, mbd::World& w, const plugin::Target& t, const plugin::Settings& s) {
      return registry.create_actor(k, w, t, s);
    };
    f.force = [this](const std::string& k, const mbd::World& w, const std::string& n, const plugin::Target& t,
                     const plugin::Settings& s, const plugin::Environment& e) {
      return registry.create_force(k, w, n, t, s, e);
    };
    return f;
  }

  dsl::LoadOptions options() const {
    dsl::LoadOptions lo;
    lo.stdlib_dir = source_dir() + "/stdlib";
    lo.manifests = &manifests;
    return lo;
  }

  /// A shipped example by file name (`examples/NAME`), with its diagnostics.
  dsl::LoadResult example(const std::string& name) const {
    return dsl::load_file(source_dir() + "/examples/" + name, options());
  }

  /// Scenario text, written to a file of its own in `dir` as a user would write it.
  dsl::LoadResult text(const fs::path& dir, const std::string& name, const std::string& body) const {
    const fs::path file = dir / (name + ".scn");
    std::ofstream(file) << body;
    return dsl::load_file(file.string(), options());
  }

  /// Compiles a checked document into a simulation with these plug-ins.
  runtime::Simulation simulation(const dsl::LoadResult& r) const {
    return runtime::Simulation(runtime::compile(r.doc, &r.sources, manifests), factories());
  }
};

/// Every diagnostic of a load, formatted as the CLI prints it.
inline std::string diagnostics(const dsl::LoadResult& r) {
  std::string all;
  for (const auto& d : r.diagnostics.all()) all += dsl::format_text(r.sources, d);
  return all;
}

}  // namespace scn::test
