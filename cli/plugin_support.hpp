#pragma once
// Loading the plug-ins for a command and giving their manifests to the language checker.
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "scn/dsl/manifests.hpp"
#include "scn/plugin/host.hpp"

namespace scn::cli {

struct LoadedPlugins {
  std::vector<std::filesystem::path> search_path;
  plugin::Registry registry;
  plugin::LoadReport report;
  dsl::ManifestRegistry manifests;  // the plug-ins' kinds, then built-in ones they do not provide
};

/// Loads every plug-in on the search path (--plugin-path dirs first).
std::unique_ptr<LoadedPlugins> load_plugins(const std::vector<std::string>& plugin_path);

/// The manifests of a registry's kinds, then the built-in table's kinds it lacks.
dsl::ManifestRegistry manifests_of(const plugin::Registry& registry);

/// Prints the load report's errors and warnings as "scn: error: ..." lines.
void print_report(const plugin::LoadReport& report, std::ostream& err);

}  // namespace scn::cli
