#include "scn/io/files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace scn::io {

namespace fs = std::filesystem;

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw WriteError("cannot write '" + tmp + "': check that the output folder is writable");
    f << text;
    if (!f.flush()) throw WriteError("writing '" + tmp + "' failed: check the free disk space");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw WriteError("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

const std::vector<std::string>& result_files() {
  static const std::vector<std::string> names = {
      "timeseries.csv", "timeseries.json", "timeseries.h5", "events.jsonl", "summary.json", "timing.json", "model.json"};
  return names;
}

void prepare_results_folder(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw WriteError("the output folder '" + dir + "' is a file: name a folder (it is created if missing)");
  fs::create_directories(dir, ec);
  if (ec) throw WriteError("cannot create the output folder '" + dir + "': " + ec.message());
  const fs::path probe = fs::path(dir) / ".scn-write-probe";
  {
    std::ofstream f(probe, std::ios::binary | std::ios::trunc);
    if (!f || !(f << "probe") || !f.flush())
      throw WriteError("cannot write into the output folder '" + dir + "': check its permissions and the free disk space");
  }
  fs::remove(probe, ec);
  for (const std::string& name : result_files()) {
    for (const char* suffix : {"", ".partial", ".tmp"}) fs::remove(fs::path(dir) / (name + suffix), ec);
  }
}

}  // namespace scn::io
