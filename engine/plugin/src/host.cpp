// Search path and discovery of plug-in libraries.
#include "scn/plugin/host.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

namespace scn::plugin {

namespace fs = std::filesystem;

namespace {

fs::path normal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

std::string suffix() { return boost::dll::shared_library::suffix().string(); }

}  // namespace

std::vector<fs::path> search_path(const std::vector<fs::path>& extra) {
  std::vector<fs::path> dirs;
  auto add = [&](const fs::path& p) {
    if (p.empty()) return;
    const fs::path n = normal(p);
    if (std::find(dirs.begin(), dirs.end(), n) == dirs.end()) dirs.push_back(n);
  };
  for (const auto& d : extra) add(d);
  if (const char* env = std::getenv("SCN_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t colon = s.find(':', start);
      add(s.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  std::error_code ec;
  const fs::path exe_dir = boost::dll::program_location(ec).parent_path();
  if (!ec && !exe_dir.empty()) {
    add(exe_dir / ".." / "plugins");
    add(exe_dir / ".." / "lib" / "scn" / "plugins");
  }
  return dirs;
}

std::vector<Candidate> discover(const std::vector<fs::path>& dirs) {
  std::vector<Candidate> out;
  std::map<std::string, fs::path> first;  // file name => the plug-in loaded under it (earlier folders win)
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      std::error_code fec;
      if (!entry.is_regular_file(fec)) continue;
      if (entry.path().extension() != suffix()) continue;
      files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      Candidate c;
      c.file = normal(f);
      c.problem = examine(c.file);
      c.is_plugin = c.problem.empty();
      if (c.is_plugin) {  // a file that is not a plug-in does not hide one of its name
        const auto [it, fresh] = first.emplace(f.filename().string(), c.file);
        if (!fresh) c.shadowed_by = it->second;
      }
      out.push_back(std::move(c));
    }
  }
  return out;
}

LoadReport load_plugins(Registry& registry, const std::vector<fs::path>& dirs) {
  LoadReport report;
  registry.set_searched(dirs);
  const std::vector<Candidate> found = discover(dirs);
  for (const auto& c : found) {
    if (!c.is_plugin) {
      std::string w = "skipped '" + c.file.string() + "': " + c.problem;
      for (const auto& o : found)
        if (o.is_plugin && o.shadowed_by.empty() && o.file.filename() == c.file.filename())
          w += "; the plug-in of the same name '" + o.file.string() + "' is loaded";
      report.warnings.push_back(w);
      continue;
    }
    if (!c.shadowed_by.empty()) {
      report.warnings.push_back("'" + c.file.string() + "' is not loaded: '" + c.shadowed_by.string() +
                                "' has the same file name and comes first on the plug-in search path");
      continue;
    }
    try {
      registry.load(c.file);
      report.loaded.push_back(c.file);
    } catch (const PluginError& e) {
      report.errors.emplace_back(e.what());
    }
  }
  return report;
}

fs::path find_plugin(const std::string& name, const std::vector<fs::path>& dirs) {
  std::vector<std::string> names = {name};
  if (fs::path(name).extension() != suffix()) {
    names.push_back(name + suffix());
    names.push_back("lib" + name + suffix());
  }
  for (const auto& dir : dirs)
    for (const auto& n : names) {
      std::error_code ec;
      if (fs::is_regular_file(dir / n, ec)) return normal(dir / n);
    }
  std::string msg = "plug-in '" + name + "' not found; looked in:";
  for (const auto& dir : dirs) {
    std::error_code ec;
    msg += "\n  " + dir.string() + (fs::is_directory(dir, ec) ? "" : "  (no such folder)");
  }
  if (dirs.empty()) msg += " (no folders)";
  msg += "\nadd its folder with --plugin-path DIR or SCN_PLUGIN_PATH=DIR";
  throw PluginError(msg);
}

}  // namespace scn::plugin
