#include "scn/io/timeseries.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "scn/io/files.hpp"

namespace scn::io {

namespace fs = std::filesystem;

const std::vector<std::string>& phase_names() {
  static const std::vector<std::string> names = {"READY", "WAIT", "ACT", "CHECK", "SEND", "END"};
  return names;
}

namespace {
std::string json_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}
}  // namespace

TimeSeriesWriter::TimeSeriesWriter(std::string dir, std::vector<Column> columns)
    : dir_(std::move(dir)), columns_(std::move(columns)) {
  if (dir_.empty()) return;
  const std::string path = (fs::path(dir_) / "timeseries.csv.partial").string();
  csv_.open(path, std::ios::binary | std::ios::trunc);
  if (!csv_) throw WriteError("cannot write '" + path + "': check that the output folder is writable");
  for (std::size_t c = 0; c < columns_.size(); ++c) csv_ << (c ? "," : "") << columns_[c].name;
  csv_ << "\n";
}

TimeSeriesWriter::~TimeSeriesWriter() = default;

void TimeSeriesWriter::append(const std::vector<double>& row) {
  ++rows_;
  if (dir_.empty()) return;
  std::string line;
  line.reserve(12 * columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c) line += ',';
    if (columns_[c].phase) {
      const auto code = static_cast<std::size_t>(row[c]);
      line += code < phase_names().size() ? phase_names()[code] : "?";
    } else {
      append_number(line, row[c]);
    }
  }
  line += '\n';
  csv_.write(line.data(), static_cast<std::streamsize>(line.size()));
  if (rows_ % 256 == 0) csv_.flush();  // a killed run keeps what it sampled
}

void TimeSeriesWriter::finish(bool hdf5, std::uint64_t hdf5_threshold) {
  if (dir_.empty() || finished_) return;
  finished_ = true;
  csv_.flush();
  const bool ok = static_cast<bool>(csv_);
  csv_.close();
  const fs::path partial = fs::path(dir_) / "timeseries.csv.partial";
  const fs::path csv = fs::path(dir_) / "timeseries.csv";
  if (!ok) throw WriteError("writing '" + partial.string() + "' failed: check the free disk space");
  std::error_code ec;
  fs::rename(partial, csv, ec);
  if (ec) throw WriteError("cannot rename '" + partial.string() + "': " + ec.message());
  std::ostringstream side;
  side << "{\n  \"columns\": [";
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    side << (c ? ",\n    " : "\n    ") << "{\"name\": \"" << json_escape(columns_[c].name) << "\", \"unit\": \""
         << json_escape(columns_[c].unit) << "\"}";
  }
  side << "\n  ],\n  \"rows\": " << rows_ << "\n}\n";
  write_atomically((fs::path(dir_) / "timeseries.json").string(), side.str());
  if (hdf5 || rows_ * columns_.size() > hdf5_threshold)
    write_hdf5_from_csv(csv.string(), columns_, (fs::path(dir_) / "timeseries.h5").string());
}

EventLog::EventLog(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) return;
  const std::string path = (fs::path(dir_) / "events.jsonl.partial").string();
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw WriteError("cannot write '" + path + "': check that the output folder is writable");
}

void EventLog::write(const std::string& json_object) {
  if (dir_.empty()) return;
  out_ << json_object << "\n";
  out_.flush();
}

void EventLog::finish() {
  if (dir_.empty() || !out_.is_open()) return;
  out_.close();
  std::error_code ec;
  fs::rename(fs::path(dir_) / "events.jsonl.partial", fs::path(dir_) / "events.jsonl", ec);
  if (ec) throw WriteError("cannot complete '" + dir_ + "/events.jsonl': " + ec.message());
}

}  // namespace scn::io
