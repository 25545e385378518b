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

}  // namespace scn::cli
