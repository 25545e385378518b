#include "scn/io/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace scn::io {

namespace fs = std::filesystem;

void append_number(std::string& out, double v) {
  char buf[32];
  // The C library's %.9g, byte for byte (the standard defines to_chars with a precision so),
  // without the locale and format parsing of printf.
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 9);
  out.append(buf, r.ptr);
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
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
    throw WriteError("the output folder '" + dir + "' exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw WriteError("cannot create folder '" + dir + "': " + ec.message());
  // A block written and synced, so that a read-only folder or a full disk shows before t = 0.
  const fs::path probe = fs::path(dir) / (".scn-write-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw WriteError("cannot write into the output folder '" + dir + "': " + std::strerror(errno) +
                     " (check its permissions)");
  const std::string block(4096, '\n');
  const bool written = ::write(fd, block.data(), block.size()) == static_cast<ssize_t>(block.size()) && ::fsync(fd) == 0;
  const int write_errno = errno;
  ::close(fd);
  fs::remove(probe, ec);
  if (!written)
    throw WriteError("cannot write into the output folder '" + dir + "': " + std::strerror(write_errno) +
                     " (check the free disk space)");
  for (const std::string& name : result_files()) {
    for (const char* suffix : {"", ".partial", ".tmp"}) fs::remove(fs::path(dir) / (name + suffix), ec);
  }
}

}  // namespace scn::io
