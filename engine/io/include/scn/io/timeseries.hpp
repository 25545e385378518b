#pragma once
// The recorded time series: streamed to `timeseries.csv.partial` row by row (so a run that
// is killed keeps what it sampled), renamed to `timeseries.csv` when the run ends, with the
// columns' units in `timeseries.json`; optionally also `timeseries.h5`.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace scn::io {

struct Column {
  std::string name;  ///< the language's observable name ("J1.angle", "W1.tension", "A1.state")
  std::string unit;  ///< SI unit ("rad", "N", "1"); "phase" for an actor's state
  bool phase = false;  ///< values are actor-phase codes, written by name in the CSV
};

/// Names of the actor phases by code (0 READY … 5 END), for `phase` columns.
const std::vector<std::string>& phase_names();

class TimeSeriesWriter {
 public:
  /// Opens `dir/timeseries.csv.partial` and writes the header. `dir` empty: records nothing.
  TimeSeriesWriter(std::string dir, std::vector<Column> columns);
  ~TimeSeriesWriter();
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;

  /// One row, a value per column.
  void append(const std::vector<double>& row);
  /// Completes the files: CSV renamed into place, the sidecar written, and `timeseries.h5`
  /// when `hdf5` is set or the series holds more than `hdf5_threshold` values.
  void finish(bool hdf5, std::uint64_t hdf5_threshold);

  [[nodiscard]] std::uint64_t rows() const { return rows_; }
  [[nodiscard]] const std::vector<Column>& columns() const { return columns_; }

 private:
  std::string dir_;
  std::vector<Column> columns_;
  std::ofstream csv_;
  std::uint64_t rows_ = 0;
  bool finished_ = false;
};

/// Writes `/timeseries` (rows × columns of doubles) with the attributes `columns` and `units`
/// and `actor_phase_codes`, read from a complete CSV written by TimeSeriesWriter.
void write_hdf5_from_csv(const std::string& csv_path, const std::vector<Column>& columns, const std::string& path);

/// The event log, one JSON object per line, streamed to `events.jsonl.partial`.
class EventLog {
 public:
  explicit EventLog(std::string dir);
  void write(const std::string& json_object);
  void finish();

 private:
  std::string dir_;
  std::ofstream out_;
};

}  // namespace scn::io
