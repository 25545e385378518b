#pragma once
// Finding plug-in libraries: the search path, listing without loading, loading them all.
//
// Search path, first match wins (a file name found in an earlier folder shadows the same
// name later, so a build tree and an install tree do not register their kinds twice):
//   1. folders given on the command line (--plugin-path), in order
//   2. $SCN_PLUGIN_PATH, ':'-separated
//   3. the build tree next to the executable:   <exe dir>/../plugins
//   4. the install tree next to the executable: <exe dir>/../lib/scn/plugins
#include <filesystem>
#include <string>
#include <vector>

#include "scn/plugin/registry.hpp"

namespace scn::plugin {

/// The folders above, in order, without duplicates (whether they exist or not).
std::vector<std::filesystem::path> search_path(const std::vector<std::filesystem::path>& extra = {});

/// A shared library found on the search path, examined without loading it.
struct Candidate {
  std::filesystem::path file;
  bool is_plugin = false;   // exports both entry points
  std::string problem;      // why it is not a plug-in (empty when it is)
  /// A plug-in of the same file name in an earlier folder, which is loaded instead of this
  /// one (empty: none). A file that is not a plug-in never shadows a later one.
  std::filesystem::path shadowed_by;
};

/// Shared libraries (*.so) in the folders, read with boost::dll::library_info (no dlopen).
std::vector<Candidate> discover(const std::vector<std::filesystem::path>& dirs);

/// Examines one file without loading it: "" when it is a scn plug-in, else the problem
/// (not a shared library; lacks `scn_plugin_register` / `scn_plugin_abi_version`).
std::string examine(const std::filesystem::path& file);

struct LoadReport {
  std::vector<std::filesystem::path> loaded;
  std::vector<std::string> errors;    // a plug-in that could not be loaded (ABI, duplicates, ...)
  std::vector<std::string> warnings;  // a shared library in a plug-in folder that is not a plug-in; a shadowed one
  bool ok() const { return errors.empty(); }
};

/// Loads every plug-in found in `dirs` into the registry; problems are collected, not thrown.
LoadReport load_plugins(Registry& registry, const std::vector<std::filesystem::path>& dirs);

/// Finds a library by file name ("libscn_actors.so") or stem ("scn_actors") on the search
/// path. Throws PluginError naming every folder it looked in.
std::filesystem::path find_plugin(const std::string& name, const std::vector<std::filesystem::path>& dirs);

}  // namespace scn::plugin
