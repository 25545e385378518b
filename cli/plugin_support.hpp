#pragma once
// Loading the plug-ins for a command, giving their manifests to the language checker and
// their kinds to the runtime; loading a scenario the way every running command does.
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "scn/dsl/frontend.hpp"
#include "scn/dsl/manifests.hpp"
#include "scn/plugin/host.hpp"
#include "scn/runtime/simulation.hpp"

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

/// The runtime's factories over a registry (which must outlive them).
runtime::Factories factories_of(const plugin::Registry& registry);

/// Loads and checks a scenario file against the plug-ins' manifests and prints its
/// diagnostics. Returns 0 to go on, else the command's exit code: 2 unreadable, 1 errors
/// (then says that nothing was `undone`, e.g. "run", and points to `scn lint`).
int load_checked(const std::string& file, const std::vector<std::pair<std::string, std::string>>& overrides,
                 const LoadedPlugins& plugins, const char* undone, std::ostream& err, dsl::LoadResult& loaded);

}  // namespace scn::cli
