#include "bem.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

namespace scn::marine {

namespace {

// ---- HDF5 (C API) ----

struct H5Handle {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  H5Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  ~H5Handle() {
    if (id >= 0 && close) close(id);
  }
};

class H5File {
 public:
  explicit H5File(const std::string& path) : path_(path), file_(-1, H5Fclose) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as return codes
    if (!std::filesystem::exists(path)) throw BemError(path + ": no such file");
    file_.id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_.id < 0) throw BemError(path + ": not an HDF5 file (expected the BEMIO layout of WEC-Sim)");
  }
  [[nodiscard]] bool exists(const std::string& name) const {
    // Walk the path: H5Lexists needs every intermediate link to exist.
    size_t pos = 0;
    while ((pos = name.find('/', pos + 1)) != std::string::npos)
      if (H5Lexists(file_.id, name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(file_.id, name.c_str(), H5P_DEFAULT) > 0;
  }
  /// A dataset of doubles with its dimensions (row-major).
  std::vector<double> read(const std::string& name, std::vector<hsize_t>* dims = nullptr) const {
    if (!exists(name)) throw BemError(path_ + ": dataset " + name + " is missing");
    H5Handle ds(H5Dopen2(file_.id, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (ds.id < 0) throw BemError(path_ + ": cannot open dataset " + name);
    H5Handle space(H5Dget_space(ds.id), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.id);
    std::vector<hsize_t> d(std::max(rank, 0));
    if (rank > 0) H5Sget_simple_extent_dims(space.id, d.data(), nullptr);
    const hsize_t n = std::accumulate(d.begin(), d.end(), hsize_t{1}, std::multiplies<>());
    std::vector<double> out(n);
    if (H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      throw BemError(path_ + ": dataset " + name + " is not numeric");
    if (dims) *dims = d;
    return out;
  }
  double scalar(const std::string& name) const {
    const auto v = read(name);
    if (v.size() != 1) throw BemError(path_ + ": dataset " + name + " should hold one number");
    return v[0];
  }
  std::string text(const std::string& name) const {
    if (!exists(name)) return {};
    H5Handle ds(H5Dopen2(file_.id, name.c_str(), H5P_DEFAULT), H5Dclose);
    H5Handle type(H5Dget_type(ds.id), H5Tclose);
    if (H5Tget_class(type.id) != H5T_STRING || H5Tis_variable_str(type.id) > 0) return {};
    const size_t n = H5Tget_size(type.id);
    std::string s(n, '\0');
    H5Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.id, n);
    if (H5Dread(ds.id, mem.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0) return {};
    s.resize(std::strlen(s.c_str()));
    return s;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  H5Handle file_;
};

void expect_dims(const H5File& f, const std::string& name, const std::vector<hsize_t>& got,
                 const std::vector<hsize_t>& want) {
  if (got == want) return;
  auto str = [](const std::vector<hsize_t>& d) {
    std::string s = "{";
    for (size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + std::to_string(d[i]);
    return s + "}";
  };
  throw BemError(f.path() + ": dataset " + name + " has dimensions " + str(got) + ", expected " + str(want));
}

Mat66 matrix66(const H5File& f, const std::string& name) {
  std::vector<hsize_t> d;
  const auto v = f.read(name, &d);
  expect_dims(f, name, d, {6, 6});
  Mat66 M;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) M(i, j) = v[i * 6 + j];
  return M;
}

// [6][6][n] → n matrices
std::vector<Mat66> matrices(const H5File& f, const std::string& name, hsize_t n) {
  std::vector<hsize_t> d;
  const auto v = f.read(name, &d);
  expect_dims(f, name, d, {6, 6, n});
  std::vector<Mat66> out(n, Mat66::Zero());
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (hsize_t k = 0; k < n; ++k) out[k](i, j) = v[(i * 6 + j) * n + k];
  return out;
}

Eigen::Vector3d vec3(const H5File& f, const std::string& name) {
  const auto v = f.read(name);
  if (v.size() != 3) throw BemError(f.path() + ": dataset " + name + " should hold three numbers");
  return {v[0], v[1], v[2]};
}

}  // namespace

BemData read_bemio_h5(const std::string& path) {
  const H5File f(path);
  BemData data;
  data.source = path;
  data.code = f.text("/bem_data/code");
  data.rho = f.scalar("/simulation_parameters/rho");
  data.g = f.scalar("/simulation_parameters/g");
  data.depth = f.exists("/simulation_parameters/water_depth") ? f.scalar("/simulation_parameters/water_depth")
                                                              : std::numeric_limits<double>::infinity();
  if (!(data.depth > 0.0)) data.depth = std::numeric_limits<double>::infinity();
  data.omega = f.read("/simulation_parameters/w");
  std::vector<double> dir = f.read("/simulation_parameters/wave_dir");
  for (double b : dir) data.headings.push_back(b * M_PI / 180.0);
  const hsize_t nw = data.omega.size(), nh = data.headings.size();
  if (nw < 2) throw BemError(path + ": /simulation_parameters/w needs at least two frequencies");
  for (hsize_t k = 1; k < nw; ++k)
    if (!(data.omega[k] > data.omega[k - 1]))
      throw BemError(path + ": /simulation_parameters/w must be ascending");
  if (f.exists("/simulation_parameters/scaled") && f.scalar("/simulation_parameters/scaled") != 0.0)
    throw BemError(path + ": scaled coefficients (/simulation_parameters/scaled = 1) are not supported; "
                          "write the file unscaled");
  for (int b = 1;; ++b) {
    const std::string root = "/body" + std::to_string(b);
    if (!f.exists(root)) break;
    BemBody body;
    body.name = f.text(root + "/properties/name");
    body.cg = vec3(f, root + "/properties/cg");
    body.cb = vec3(f, root + "/properties/cb");
    body.volume = f.scalar(root + "/properties/disp_vol");
    if (f.exists(root + "/properties/dof") && f.scalar(root + "/properties/dof") != 6.0)
      throw BemError(path + ": " + root + " has generalised modes (dof != 6), which are not supported");
    const std::string hc = root + "/hydro_coeffs";
    body.added_mass_inf = matrix66(f, hc + "/added_mass/inf_freq");
    body.has_added_mass_inf = true;
    body.added_mass = matrices(f, hc + "/added_mass/all", nw);
    body.damping = matrices(f, hc + "/radiation_damping/all", nw);
    if (f.exists(hc + "/linear_restoring_stiffness")) {
      body.stiffness = matrix66(f, hc + "/linear_restoring_stiffness");
      body.has_stiffness = true;
    }
    // Excitation [dof][heading][ω] as re/im.
    std::vector<hsize_t> d;
    const auto re = f.read(hc + "/excitation/re", &d);
    expect_dims(f, hc + "/excitation/re", d, {6, nh, nw});
    const auto im = f.read(hc + "/excitation/im", &d);
    expect_dims(f, hc + "/excitation/im", d, {6, nh, nw});
    body.excitation.resize(6 * nh * nw);
    for (int dof = 0; dof < 6; ++dof)
      for (hsize_t h = 0; h < nh; ++h)
        for (hsize_t k = 0; k < nw; ++k) {
          const size_t src = (dof * nh + h) * nw + k;
          body.excitation[(h * nw + k) * 6 + dof] = {re[src], im[src]};
        }
    const std::string irf = hc + "/radiation_damping/impulse_response_fun";
    if (f.exists(irf + "/K") && f.exists(irf + "/t")) {
      body.irf_time = f.read(irf + "/t");
      body.irf = matrices(f, irf + "/K", body.irf_time.size());
    }
    const std::string ss = hc + "/radiation_damping/state_space";
    if (f.exists(ss + "/it") && f.exists(ss + "/A/all")) {
      const Mat66 order = matrix66(f, ss + "/it");
      std::vector<hsize_t> da, db, dc;
      const auto A = f.read(ss + "/A/all", &da);
      const auto B = f.read(ss + "/B/all", &db);
      const auto C = f.read(ss + "/C/all", &dc);
      const Mat66 D = f.exists(ss + "/D/all") ? matrix66(f, ss + "/D/all") : Mat66::Zero();
      if (da.size() != 4 || da[0] != 6 || da[1] != 6 || da[2] != da[3])
        throw BemError(path + ": " + ss + "/A/all should have dimensions {6, 6, r, r}");
      const hsize_t r = da[2];
      expect_dims(f, ss + "/B/all", db, {6, 6, r, 1});
      expect_dims(f, ss + "/C/all", dc, {6, 6, 1, r});
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          const int n = static_cast<int>(order(i, j));
          if (n <= 0) continue;
          if (static_cast<hsize_t>(n) > r) throw BemError(path + ": " + ss + "/it exceeds the stored order");
          StateSpacePair p;
          p.i = i;
          p.j = j;
          p.A.resize(n, n);
          p.B.resize(n);
          p.C.resize(n);
          p.D = D(i, j);
          const size_t base = static_cast<size_t>(i * 6 + j);
          for (int a = 0; a < n; ++a) {
            for (int c = 0; c < n; ++c) p.A(a, c) = A[(base * r + a) * r + c];
            p.B(a) = B[base * r + a];
            p.C(a) = C[base * r + a];
          }
          body.state_space.push_back(std::move(p));
        }
    }
    data.bodies.push_back(std::move(body));
  }
  if (data.bodies.empty()) throw BemError(path + ": no /body1 group (expected the BEMIO layout of WEC-Sim)");
  return data;
}

// ---- WAMIT text output ----

namespace {

// Length exponent of WAMIT's non-dimensionalisation: k = 3 (both translations), 4 (mixed),
// 5 (both rotations) for A and B; m = 2 (force), 3 (moment) for X.
int radiation_exponent(int i, int j) { return 3 + (i >= 3) + (j >= 3); }
int excitation_exponent(int i) { return 2 + (i >= 3); }

std::vector<std::vector<double>> numeric_rows(const std::string& path, size_t columns) {
  std::ifstream in(path);
  if (!in) throw BemError(path + ": cannot open the file");
  std::vector<std::vector<double>> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream s(line);
    std::vector<double> row;
    std::string tok;
    while (s >> tok) {
      try {
        size_t used = 0;
        row.push_back(std::stod(tok, &used));
        if (used != tok.size()) throw std::invalid_argument(tok);
      } catch (const std::exception&) {
        throw BemError(path + ":" + std::to_string(n) + ": '" + tok + "' is not a number (expected " +
                       std::to_string(columns) + " numbers per line)");
      }
    }
    if (row.empty()) continue;
    if (row.size() != columns)
      throw BemError(path + ":" + std::to_string(n) + ": " + std::to_string(row.size()) + " numbers, expected " +
                     std::to_string(columns));
    const int i = static_cast<int>(row[columns == 5 ? 1 : 2]);
    const int j = columns == 5 ? static_cast<int>(row[2]) : 1;
    if (i < 1 || i > 6 || j < 1 || j > 6 || row[columns == 5 ? 1 : 2] != i)
      throw BemError(path + ":" + std::to_string(n) + ": mode index out of 1..6 (only one body of six "
                                                     "degrees of freedom is supported)");
    rows.push_back(std::move(row));
  }
  return rows;
}

size_t index_of(const std::vector<double>& sorted, double v) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), v - 1e-9 * std::max(1.0, std::abs(v)));
  return static_cast<size_t>(it - sorted.begin());
}

}  // namespace

BemData read_wamit(const std::string& path_1, const std::string& path_3, double ulen) {
  if (!(ulen > 0.0)) throw BemError(path_1 + ": ULEN must be positive");
  BemData data;
  data.source = path_1;
  data.code = "WAMIT";
  data.depth = std::numeric_limits<double>::infinity();
  BemBody body;
  body.name = std::filesystem::path(path_1).stem().string();
  // .1: PER I J Ā B̄  with Ā = A/(ρ L^k), B̄ = B/(ρ ω L^k); PER = −1: ω = ∞, PER = 0: ω = 0.
  const auto rows1 = numeric_rows(path_1, 5);
  std::vector<double> omega;
  for (const auto& r : rows1)
    if (r[0] > 0.0) omega.push_back(2.0 * M_PI / r[0]);
  std::sort(omega.begin(), omega.end());
  omega.erase(std::unique(omega.begin(), omega.end(), [](double a, double b) { return std::abs(a - b) <= 1e-9 * b; }),
              omega.end());
  if (omega.size() < 2) throw BemError(path_1 + ": needs at least two wave periods");
  data.omega = omega;
  body.added_mass.assign(omega.size(), Mat66::Zero());
  body.damping.assign(omega.size(), Mat66::Zero());
  for (const auto& r : rows1) {
    const int i = static_cast<int>(r[1]) - 1, j = static_cast<int>(r[2]) - 1;
    const double scale = std::pow(ulen, radiation_exponent(i, j));
    if (r[0] < 0.0) {
      body.added_mass_inf(i, j) = r[3] * scale;
      body.has_added_mass_inf = true;
    } else if (r[0] > 0.0) {
      const size_t k = index_of(omega, 2.0 * M_PI / r[0]);
      body.added_mass[k](i, j) = r[3] * scale;
      body.damping[k](i, j) = r[4] * scale;
    }
  }
  // .3: PER BETA I Mod Pha Re Im  with X̄ = X/(ρ g A L^m), BETA in degrees.
  if (!path_3.empty()) {
    const auto rows3 = numeric_rows(path_3, 7);
    std::vector<double> headings;
    for (const auto& r : rows3) headings.push_back(r[1] * M_PI / 180.0);
    std::sort(headings.begin(), headings.end());
    headings.erase(std::unique(headings.begin(), headings.end(),
                               [](double a, double b) { return std::abs(a - b) <= 1e-9; }),
                   headings.end());
    data.headings = headings;
    const size_t nw = omega.size();
    body.excitation.assign(6 * nw * headings.size(), {0.0, 0.0});
    for (const auto& r : rows3) {
      if (!(r[0] > 0.0)) continue;
      const size_t k = index_of(omega, 2.0 * M_PI / r[0]);
      if (k >= nw || std::abs(omega[k] - 2.0 * M_PI / r[0]) > 1e-6 * omega[k])
        throw BemError(path_3 + ": period " + std::to_string(r[0]) + " s is not in " + path_1);
      const size_t h = index_of(headings, r[1] * M_PI / 180.0);
      const int i = static_cast<int>(r[2]) - 1;
      body.excitation[(h * nw + k) * 6 + i] = std::complex<double>(r[5], r[6]) * std::pow(ulen, excitation_exponent(i));
    }
  } else {
    data.headings = {0.0};
    body.excitation.assign(6 * omega.size(), {0.0, 0.0});
  }
  data.bodies.push_back(std::move(body));
  return data;
}

BemData read_bem(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string ext = p.extension().string();
  if (ext == ".h5" || ext == ".hdf5") return read_bemio_h5(path);
  if (ext == ".1") {
    std::filesystem::path p3 = p;
    p3.replace_extension(".3");
    return read_wamit(path, std::filesystem::exists(p3) ? p3.string() : std::string());
  }
  throw BemError(path + ": unknown BEM file type '" + ext + "' (expected a BEMIO .h5 file or a WAMIT .1 file)");
}

std::vector<Mat66> impulse_response_from_damping(const BemData& data, int body, const std::vector<double>& t) {
  const BemBody& b = data.bodies.at(body);
  const auto& w = data.omega;
  std::vector<Mat66> K(t.size(), Mat66::Zero());
  for (size_t n = 0; n < t.size(); ++n) {
    Mat66 sum = Mat66::Zero();
    for (size_t k = 0; k + 1 < w.size(); ++k) {
      const double dw = w[k + 1] - w[k];
      sum += (0.5 * dw) * (b.damping[k] * (w[k] * std::cos(w[k] * t[n])) +
                           b.damping[k + 1] * (w[k + 1] * std::cos(w[k + 1] * t[n])));
    }
    K[n] = (2.0 / M_PI) * sum;
  }
  return K;
}

Mat66 interpolate(const std::vector<double>& omega, const std::vector<Mat66>& values, double w) {
  if (w <= omega.front()) return values.front();
  if (w >= omega.back()) return values.back();
  const size_t k = static_cast<size_t>(std::upper_bound(omega.begin(), omega.end(), w) - omega.begin()) - 1;
  const double s = (w - omega[k]) / (omega[k + 1] - omega[k]);
  return (1.0 - s) * values[k] + s * values[k + 1];
}

}  // namespace scn::marine
