#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scn/io/files.hpp"
#include "scn/io/timeseries.hpp"

namespace scn::io {

namespace {
// Closes an HDF5 handle on scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

void check(bool ok, const std::string& path, const char* what) {
  if (!ok) throw WriteError("writing '" + path + "' failed (" + what + "): check the disk and the folder's permissions");
}
}  // namespace

void write_hdf5_from_csv(const std::string& csv_path, const std::vector<Column>& cols, const std::string& path) {
  std::vector<std::string> columns, units;
  for (const Column& c : cols) {
    columns.push_back(c.name);
    units.push_back(c.unit);
  }
  std::vector<double> values;
  {
    std::ifstream in(csv_path, std::ios::binary);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::size_t c = 0, start = 0;
      while (start <= line.size() && c < cols.size()) {
        const std::size_t end = std::min(line.find(',', start), line.size());
        const std::string cell = line.substr(start, end - start);
        if (cols[c].phase) {
          double code = -1;
          for (std::size_t k = 0; k < phase_names().size(); ++k)
            if (phase_names()[k] == cell) code = static_cast<double>(k);
          values.push_back(code);
        } else {
          values.push_back(std::strtod(cell.c_str(), nullptr));
        }
        ++c;
        start = end + 1;
      }
      for (; c < cols.size(); ++c) values.push_back(0.0);
    }
  }
  const std::string tmp = path + ".tmp";
  const hsize_t ncols = columns.size();
  const hsize_t nrows = ncols ? values.size() / ncols : 0;
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as return codes
    Handle file{H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose};
    check(file.id >= 0, tmp, "create");
    const hsize_t dims[2] = {nrows, ncols};
    Handle space{H5Screate_simple(2, dims, nullptr), H5Sclose};
    Handle props{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
    if (nrows > 0 && ncols > 0) {
      const hsize_t chunk[2] = {std::min<hsize_t>(nrows, 4096), ncols};
      H5Pset_chunk(props.id, 2, chunk);
      H5Pset_deflate(props.id, 4);
    }
    Handle data{H5Dcreate2(file.id, "/timeseries", H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, props.id, H5P_DEFAULT),
                H5Dclose};
    check(data.id >= 0, tmp, "dataset");
    if (nrows > 0) check(H5Dwrite(data.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0, tmp, "write");

    // Column names as a variable-length string array attribute.
    std::vector<const char*> names;
    for (const auto& c : columns) names.push_back(c.c_str());
    Handle str{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(str.id, H5T_VARIABLE);
    const hsize_t n = names.size();
    Handle aspace{H5Screate_simple(1, &n, nullptr), H5Sclose};
    Handle attr{H5Acreate2(data.id, "columns", str.id, aspace.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    check(attr.id >= 0 && H5Awrite(attr.id, str.id, names.data()) >= 0, tmp, "columns");
    std::vector<const char*> unit_names;
    for (const auto& u : units) unit_names.push_back(u.c_str());
    Handle uattr{H5Acreate2(data.id, "units", str.id, aspace.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    check(uattr.id >= 0 && H5Awrite(uattr.id, str.id, unit_names.data()) >= 0, tmp, "units");
    const char* codes = "actor .state columns: 0 READY, 1 WAIT, 2 ACT, 3 CHECK, 4 SEND, 5 END";
    Handle scalar{H5Screate(H5S_SCALAR), H5Sclose};
    Handle cattr{H5Acreate2(data.id, "actor_phase_codes", str.id, scalar.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    check(cattr.id >= 0 && H5Awrite(cattr.id, str.id, &codes) >= 0, tmp, "attributes");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace scn::io
