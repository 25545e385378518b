#pragma once
// The time series as an HDF5 file, for runs too large for CSV to be convenient.
#include <string>
#include <vector>

namespace scn::runtime {

/// Writes `/timeseries` (rows × columns of doubles, row-major) with the attribute `columns`
/// (the column names, as in timeseries.csv) and `/actor_phase_codes` documenting the codes of
/// the `.state` columns. Written under a temporary name, then renamed. Throws RunError.
void write_timeseries_hdf5(const std::string& path, const std::vector<std::string>& columns,
                           const std::vector<double>& values);

}  // namespace scn::runtime
