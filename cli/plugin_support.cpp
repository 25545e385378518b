#include "plugin_support.hpp"

#include <ostream>

namespace scn::cli {

dsl::ManifestRegistry manifests_of(const plugin::Registry& registry) {
  dsl::ManifestRegistry out;
  for (const auto& a : registry.actors()) out.add_actor(*a.manifest);
  for (const auto& f : registry.forces()) out.add_force(*f.manifest);
  // Kinds no plug-in provides keep their built-in manifests, so lint works without plug-ins.
  const dsl::ManifestRegistry builtin = dsl::builtin_manifests();
  for (const auto& n : builtin.actor_names()) out.add_actor(*builtin.actor(n));
  for (const auto& n : builtin.force_names()) out.add_force(*builtin.force(n));
  return out;
}

std::unique_ptr<LoadedPlugins> load_plugins(const std::vector<std::string>& plugin_path) {
  auto p = std::make_unique<LoadedPlugins>();
  std::vector<std::filesystem::path> extra(plugin_path.begin(), plugin_path.end());
  p->search_path = plugin::search_path(extra);
  p->report = plugin::load_plugins(p->registry, p->search_path);
  for (const auto& d : extra) {
    std::error_code ec;
    if (!std::filesystem::is_directory(d, ec))
      p->report.warnings.push_back("--plugin-path '" + d.string() + "' is not a folder");
  }
  p->manifests = manifests_of(p->registry);
  return p;
}

void print_report(const plugin::LoadReport& report, std::ostream& err) {
  for (const auto& e : report.errors) err << "scn: error: " << e << "\n";
  for (const auto& w : report.warnings) err << "scn: warning: " << w << "\n";
}

runtime::Factories factories_of(const plugin::Registry& reg) {
  runtime::Factories f;
  f.actor = [&reg](const std::string& kind, mbd::World& w, const plugin::Target& t, const plugin::Settings& s) {
    return reg.create_actor(kind, w, t, s);
  };
  f.force = [&reg](const std::string& kind, const mbd::World& w, const std::string& name, const plugin::Target& t,
                   const plugin::Settings& s, const plugin::Environment& e) { return reg.create_force(kind, w, name, t, s, e); };
  return f;
}

int load_checked(const std::string& file, const std::vector<std::pair<std::string, std::string>>& overrides,
                 const LoadedPlugins& plugins, const char* undone, std::ostream& err, dsl::LoadResult& loaded) {
  dsl::LoadOptions lo;
  lo.overrides = overrides;
  lo.manifests = &plugins.manifests;
  loaded = dsl::load_file(file, lo);
  for (const auto& d : loaded.diagnostics.all()) err << dsl::format_text(loaded.sources, d);
  if (loaded.unreadable) return 2;
  if (loaded.diagnostics.error_count() > 0) {
    err << "scn: " << file << ": " << loaded.diagnostics.error_count() << " error(s); nothing was " << undone
        << " (see `scn lint " << file << "`)\n";
    return 1;
  }
  return 0;
}

}  // namespace scn::cli
