#pragma once
// Frequency-domain hydrodynamic coefficients of floating bodies from boundary-element codes:
// the BEMIO HDF5 layout (WEC-Sim, HydroChrono) and WAMIT's `.1` (added mass and damping) and
// `.3` (excitation) text files.
//
// Values are kept normalised as BEMIO stores them, whatever the source:
//   A/ρ (m³, m⁴, m⁵), B/(ρω) (same units), C/(ρg) (m², m³, m⁴), X/(ρg) per unit wave
//   amplitude (m², m³), K/ρ (m³/s², …).
// Degrees of freedom in BEM order: surge, sway, heave, roll, pitch, yaw (translations in m,
// rotations in rad) about the body's BEM reference point, axes of the BEM frame (z up, the
// still-water level at z = 0). Complex excitation with WAMIT's time convention
// F(t) = Re{ρ g X a e^{iωt}} for an incident wave η = Re{a e^{iωt}} at the reference point.
// The restoring matrix of a BEMIO file includes the gravity term of roll and pitch
// (−ρ∇ g z_g, the body floating freely with m = ρ∇).
#include <Eigen/Core>

#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

namespace scn::marine {

using Mat66 = Eigen::Matrix<double, 6, 6>;

/// A file that cannot be read or does not hold what is needed; the message names the file,
/// the dataset or line, and what was expected.
class BemError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A state-space realisation of one radiation kernel K_ij (normalised by ρ):
///   ż = A z + B u_j,  y = C z + D u_j,  K_ij(t) = C e^{At} B.
struct StateSpacePair {
  int i = 0, j = 0;
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double D = 0.0;
};

struct BemBody {
  std::string name;
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();  ///< centre of gravity (m), BEM frame
  Eigen::Vector3d cb = Eigen::Vector3d::Zero();  ///< centre of buoyancy (m)
  double volume = 0.0;                           ///< displaced volume ∇ (m³)

  Mat66 added_mass_inf = Mat66::Zero();          ///< A∞/ρ
  bool has_added_mass_inf = false;               ///< the file gives A∞ (WAMIT: rows with PER = −1)
  std::vector<Mat66> added_mass;                 ///< A(ω_k)/ρ, one per frequency
  std::vector<Mat66> damping;                    ///< B(ω_k)/(ρ ω_k)
  Mat66 stiffness = Mat66::Zero();               ///< C/(ρ g)
  bool has_stiffness = false;
  /// X(ω_k, β_h)/(ρ g) for dof d at excitation[(h · n_ω + k) · 6 + d].
  std::vector<std::complex<double>> excitation;

  /// Radiation impulse response K(t_n)/ρ on the grid irf_time (empty when the file has none).
  std::vector<double> irf_time;
  std::vector<Mat66> irf;
  /// State-space realisation of K from the file (empty when it has none).
  std::vector<StateSpacePair> state_space;

  [[nodiscard]] std::complex<double> x(int dof, int heading, int freq, int n_freq) const {
    return excitation[(static_cast<size_t>(heading) * n_freq + freq) * 6 + dof];
  }
};

struct BemData {
  std::string source;                 ///< the file (for messages)
  std::string code;                   ///< BEM code named in the file ("WAMIT", …)
  double rho = 1000.0;                ///< ρ the file was written with (kg/m³)
  double g = 9.81;                    ///< g the file was written with (m/s²)
  double depth = 0.0;                 ///< water depth (m); infinite as +inf
  std::vector<double> omega;          ///< ω_k (rad/s), ascending
  std::vector<double> headings;       ///< β_h (rad), ascending
  std::vector<BemBody> bodies;
};

/// Reads a BEMIO HDF5 file (bodies body1, body2, …). Throws BemError.
BemData read_bemio_h5(const std::string& path);

/// Reads WAMIT output: `.1` (added mass, damping; periods, PER = −1 infinite and 0 zero
/// frequency) and `.3` (excitation; headings in degrees, phases in degrees), one body of six
/// degrees of freedom, non-dimensionalised with the length `ulen` (m, WAMIT's ULEN). The
/// `.3` path may be empty (no excitation). Throws BemError naming file and line.
BemData read_wamit(const std::string& path_1, const std::string& path_3, double ulen = 1.0);

/// Reads `path` by its extension: `.h5`/`.hdf5` through read_bemio_h5, `.1` through
/// read_wamit (with the `.3` of the same stem when it exists).
BemData read_bem(const std::string& path);

/// Radiation impulse response from the damping by the cosine transform
///   K(t)/ρ = (2/π) ∫₀^∞ (B(ω)/ρ) cos(ωt) dω,
/// trapezoidal over the file's frequencies (B(ω)/ρ = stored value · ω), at the times t.
std::vector<Mat66> impulse_response_from_damping(const BemData& data, int body, const std::vector<double>& t);

/// Linear interpolation of a per-frequency matrix at ω (clamped to the file's range).
Mat66 interpolate(const std::vector<double>& omega, const std::vector<Mat66>& values, double w);

}  // namespace scn::marine
