// BEM readers against public references: the floating sphere of radius 5 m (a hemisphere
// below the still-water level) and small WAMIT files written here.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "bem.hpp"
#include "radiation_fit.hpp"

namespace scn::marine {
namespace {

constexpr double kRadius = 5.0;

const BemData& sphere() {
  static const BemData d = [] {
    if (std::string(SCN_SPHERE_H5).empty()) return BemData{};
    return read_bemio_h5(SCN_SPHERE_H5);
  }();
  return d;
}

#define REQUIRE_SPHERE()                                                              \
  if (sphere().bodies.empty()) GTEST_SKIP() << "sphere.h5 not found (set SCN_SPHERE_H5)"

TEST(Bemio, SphereGeometryAndHydrostatics) {
  REQUIRE_SPHERE();
  const BemData& d = sphere();
  EXPECT_EQ(d.code, "WAMIT");
  EXPECT_DOUBLE_EQ(d.rho, 1000.0);
  ASSERT_EQ(d.bodies.size(), 1u);
  const BemBody& b = d.bodies[0];
  EXPECT_EQ(b.name, "sphere");
  ASSERT_EQ(b.added_mass.size(), d.omega.size());
  ASSERT_EQ(d.headings.size(), 1u);
  // Hemisphere: ∇ = (2/3) π r³, centre of buoyancy 3r/8 below the surface, waterplane π r².
  EXPECT_NEAR(b.volume, 2.0 / 3.0 * M_PI * std::pow(kRadius, 3), 1e-3 * b.volume);
  EXPECT_NEAR(b.cb.z(), -3.0 * kRadius / 8.0, 1e-3 * kRadius);
  EXPECT_NEAR(b.stiffness(2, 2), M_PI * kRadius * kRadius, 1e-3 * b.stiffness(2, 2));
  // Roll and pitch include the gravity term: C44/(ρg) = π r⁴/4 + ∇ (z_b − z_g).
  const double c44 = M_PI * std::pow(kRadius, 4) / 4.0 + b.volume * (b.cb.z() - b.cg.z());
  EXPECT_NEAR(b.stiffness(3, 3), c44, 2e-3 * c44);
  EXPECT_NEAR(b.stiffness(4, 4), c44, 2e-3 * c44);
}

TEST(Bemio, SphereAddedMassAndExcitationLimits) {
  REQUIRE_SPHERE();
  const BemData& d = sphere();
  const BemBody& b = d.bodies[0];
  // Heave added mass of a floating hemisphere at infinite frequency: half its displaced
  // mass (Hulme 1982), A33(∞)/ρ = π r³ / 3.
  EXPECT_NEAR(b.added_mass_inf(2, 2), M_PI * std::pow(kRadius, 3) / 3.0, 5e-3 * b.added_mass_inf(2, 2));
  // Symmetry: surge equals sway, A15 = −A24.
  EXPECT_NEAR(b.added_mass_inf(0, 0), b.added_mass_inf(1, 1), 1e-4 * b.added_mass_inf(0, 0));
  EXPECT_NEAR(b.added_mass_inf(0, 4), -b.added_mass_inf(1, 3), 1e-4 * std::abs(b.added_mass_inf(0, 4)));
  // Long waves: the heave excitation tends to the hydrostatic force ρ g Awp a, in phase.
  const std::complex<double> x3 = b.x(2, 0, 0, static_cast<int>(d.omega.size()));
  EXPECT_NEAR(std::abs(x3), b.stiffness(2, 2), 5e-3 * b.stiffness(2, 2));
  EXPECT_NEAR(std::arg(x3), 0.0, 1e-2);
  // Damping is non-negative on the diagonal (radiated power ≥ 0) up to the panel method's
  // noise at high frequencies (heave: −1e-4 of the peak); yaw radiates nothing.
  double bmax = 0.0;
  for (const auto& B : b.damping) bmax = std::max(bmax, B.diagonal().maxCoeff());
  for (const auto& B : b.damping)
    for (int i = 0; i < 5; ++i) EXPECT_GE(B(i, i), -1e-3 * bmax) << "dof " << i + 1;
}

// K(t) = (2/π) ∫ B(ω) cos(ωt) dω from the file's damping matches the file's impulse response.
TEST(Bemio, ImpulseResponseFromDampingMatchesTheFile) {
  REQUIRE_SPHERE();
  const BemData& d = sphere();
  const BemBody& b = d.bodies[0];
  ASSERT_FALSE(b.irf.empty());
  const auto K = impulse_response_from_damping(d, 0, b.irf_time);
  for (int dof : {0, 2, 4}) {
    double kmax = 0.0, err = 0.0;
    for (size_t n = 0; n < K.size(); ++n) {
      kmax = std::max(kmax, std::abs(b.irf[n](dof, dof)));
      err = std::max(err, std::abs(K[n](dof, dof) - b.irf[n](dof, dof)));
    }
    EXPECT_LT(err, 0.02 * kmax) << "dof " << dof + 1;
  }
}

// The file's state-space realisation reproduces its impulse response: K(t) = C e^{At} B
// (integrated here as ż = A z, z(0) = B, K = C z).
TEST(Bemio, StateSpaceRealisationReproducesTheImpulseResponse) {
  REQUIRE_SPHERE();
  const BemBody& b = sphere().bodies[0];
  ASSERT_FALSE(b.state_space.empty());
  for (const auto& s : b.state_space) {
    if (s.i != s.j || s.i > 4) continue;
    Eigen::VectorXd z = s.B;
    const double h = 1e-3;
    double kmax = 0.0, err = 0.0;
    size_t n = 0;
    for (double t = 0.0; n < b.irf_time.size(); t += h) {
      if (std::abs(t - b.irf_time[n]) < 0.5 * h) {
        kmax = std::max(kmax, std::abs(b.irf[n](s.i, s.j)));
        if (t > 0.2) err = std::max(err, std::abs(s.C.dot(z) - b.irf[n](s.i, s.j)));
        ++n;
      }
      const Eigen::VectorXd k1 = s.A * z, k2 = s.A * (z + 0.5 * h * k1), k3 = s.A * (z + 0.5 * h * k2),
                            k4 = s.A * (z + h * k3);
      z += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_LT(err, 0.1 * kmax) << "pair " << s.i + 1 << s.j + 1;
  }
}

TEST(Bemio, MissingOrForeignFileIsAClearError) {
  try {
    read_bemio_h5("/nonexistent/sphere.h5");
    FAIL();
  } catch (const BemError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/sphere.h5: no such file"), std::string::npos);
  }
  const auto p = std::filesystem::temp_directory_path() / "scn_bem_not_hdf5.h5";
  std::ofstream(p) << "not hdf5\n";
  try {
    read_bem(p.string());
    FAIL();
  } catch (const BemError& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos);
  }
  EXPECT_THROW(read_bem("x.nc"), BemError);
}

// WAMIT .1/.3: non-dimensional values Ā = A/(ρ L^k), B̄ = B/(ρ ω L^k), X̄ = X/(ρ g A L^m) are
// scaled back to BEMIO's normalisation with L = ULEN; PER = −1 is infinite frequency.
TEST(Wamit, ReadsAddedMassDampingAndExcitation) {
  const auto dir = std::filesystem::temp_directory_path() / "scn_wamit_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f1(dir / "box.1");
    f1 << "  -1.000000E+00   3   3  2.000000E+00\n";  // four numbers: WAMIT writes five
  }
  EXPECT_THROW(read_wamit((dir / "box.1").string(), "", 1.0), BemError);
  {
    std::ofstream f1(dir / "box.1");
    f1 << "  -1.000000E+00   3   3  2.000000E+00  0.000000E+00\n"
          "   6.283185E+00   3   3  2.500000E+00  1.500000E+00\n"
          "   6.283185E+00   1   5  0.500000E+00  0.250000E+00\n"
          "   3.141593E+00   3   3  2.200000E+00  1.000000E+00\n";
    std::ofstream f3(dir / "box.3");
    f3 << "   6.283185E+00   0.000000E+00   3  1.000000E+00  0.000000E+00  1.000000E+00  0.000000E+00\n"
          "   3.141593E+00   0.000000E+00   3  0.800000E+00 -9.000000E+01  0.000000E+00 -0.800000E+00\n"
          "   3.141593E+00   0.000000E+00   5  0.100000E+00  0.000000E+00  0.100000E+00  0.000000E+00\n";
  }
  const double L = 2.0;
  const BemData d = read_wamit((dir / "box.1").string(), (dir / "box.3").string(), L);
  ASSERT_EQ(d.omega.size(), 2u);
  EXPECT_NEAR(d.omega[0], 1.0, 1e-6);  // period 2π s
  EXPECT_NEAR(d.omega[1], 2.0, 1e-6);  // period π s
  const BemBody& b = d.bodies[0];
  EXPECT_TRUE(b.has_added_mass_inf);
  EXPECT_NEAR(b.added_mass_inf(2, 2), 2.0 * std::pow(L, 3), 1e-12);
  EXPECT_NEAR(b.added_mass[0](2, 2), 2.5 * std::pow(L, 3), 1e-12);
  EXPECT_NEAR(b.damping[0](2, 2), 1.5 * std::pow(L, 3), 1e-12);
  EXPECT_NEAR(b.added_mass[0](0, 4), 0.5 * std::pow(L, 4), 1e-12);
  EXPECT_NEAR(b.added_mass[1](2, 2), 2.2 * std::pow(L, 3), 1e-12);
  ASSERT_EQ(d.headings.size(), 1u);
  EXPECT_NEAR(b.x(2, 0, 0, 2).real(), 1.0 * L * L, 1e-12);
  EXPECT_NEAR(b.x(2, 0, 1, 2).imag(), -0.8 * L * L, 1e-12);
  EXPECT_NEAR(b.x(4, 0, 1, 2).real(), 0.1 * std::pow(L, 3), 1e-12);
  // read_bem finds the .3 next to the .1.
  EXPECT_EQ(read_bem((dir / "box.1").string()).bodies[0].excitation.size(), b.excitation.size());
}

TEST(Wamit, BadLineNamesFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "scn_wamit_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / "bad.1";
  {
    std::ofstream f(p);
    f << "   6.283185E+00   3   3  2.5  1.5\n"
         "   3.141593E+00   3   x  2.2  1.0\n";
  }
  try {
    read_wamit(p.string(), "", 1.0);
    FAIL();
  } catch (const BemError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":2: 'x' is not a number"), std::string::npos) << e.what();
  }
}


// The state-space fit of the sphere's radiation (frequency domain, poles shared within the
// coupled surge–pitch and sway–roll blocks). The file's data approach an irregular frequency
// near 12 rad/s (A33 rises past A∞ at 10.7 rad/s); the fitted band stops where every pair fits
// within 2 %, well above the wave frequencies (at least 6 rad/s, a 1 s period). In it every
// pair is within 2 % of K̂(iω) = B + iω (A − A∞); every pole is in the left half-plane; the
// passivity compensation is under 2 % of the pair's peak and gives no damping at zero
// frequency; the assembled 6×6 is passive.
TEST(RadiationFit, SphereFitIsStablePassiveAndClose) {
  REQUIRE_SPHERE();
  const BemData& d = sphere();
  const RadiationFit f = fit_radiation(d, 0);
  ASSERT_EQ(f.report.size(), 9u);  // 11 15 51 55, 22 24 42 44, 33 (yaw is noise)
  for (const PairFit& r : f.report) {
    EXPECT_LE(r.error, 0.02) << "K" << r.i + 1 << r.j + 1;
    EXPECT_LE(r.shift, 0.02) << "K" << r.i + 1 << r.j + 1;
    EXPECT_LE(r.order, 10);
  }
  for (const StateSpacePair& s : f.pairs) {
    EXPECT_LT(s.A.eigenvalues().real().maxCoeff(), 0.0) << "K" << s.i + 1 << s.j + 1;
    const double dc = s.D - s.C.dot(s.A.partialPivLu().solve(s.B));
    EXPECT_NEAR(dc, 0.0, 1e-9 * std::abs(s.C.dot(s.B))) << "K" << s.i + 1 << s.j + 1;  // no damping at ω = 0
  }
  EXPECT_GE(f.passivity.worst, -1e-6);
  EXPECT_GE(passivity(f.pairs, 1e-4, 200.0).worst, -1e-6);
  EXPECT_GE(f.max_frequency, 6.0);
  EXPECT_LT(f.max_frequency, 10.7);
  // Against the data in heave, independently of the fit's own report, over the band.
  double err = 0.0, peak = 0.0;
  for (size_t k = 0; k < d.omega.size() && d.omega[k] <= f.max_frequency; ++k) {
    const Mat66c ref = radiation_response(d.bodies[0], d.omega[k], k), fit = response(f.pairs, d.omega[k]);
    err = std::max(err, std::abs(fit(2, 2) - ref(2, 2)));
    peak = std::max(peak, std::abs(ref(2, 2)));
  }
  EXPECT_LT(err, 0.02 * peak);
}

// The fit's impulse response C e^{At} B follows the file's K(t), which the fit never saw, within
// 3.5 % of its peak from t = 0.5 s on, for heave, surge and pitch. Near t = 0 they differ by up
// to 20 %: K(0) = (2/π) ∫ B dω holds the damping above the fitted frequencies.
TEST(RadiationFit, FitFollowsTheFileImpulseResponse) {
  REQUIRE_SPHERE();
  const BemBody& b = sphere().bodies[0];
  int checked = 0;
  for (const auto& s : fit_radiation(sphere(), 0).pairs) {
    if (s.i != s.j || (s.i != 0 && s.i != 2 && s.i != 4)) continue;
    Eigen::VectorXd z = s.B;
    const double h = 1e-3;
    double kmax = 0.0, late = 0.0, first = 0.0;
    size_t n = 0;
    for (double t = 0.0; n < b.irf_time.size(); t += h) {
      if (std::abs(t - b.irf_time[n]) < 0.5 * h) {
        const double e = std::abs(s.C.dot(z) - b.irf[n](s.i, s.j));
        kmax = std::max(kmax, std::abs(b.irf[n](s.i, s.j)));
        if (n == 0) first = e;
        if (t >= 0.5) late = std::max(late, e);
        ++n;
      }
      const Eigen::VectorXd k1 = s.A * z, k2 = s.A * (z + 0.5 * h * k1), k3 = s.A * (z + 0.5 * h * k2),
                            k4 = s.A * (z + h * k3);
      z += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_LT(late, 0.035 * kmax) << "pair " << s.i + 1 << s.j + 1;
    EXPECT_LT(first, 0.2 * kmax) << "pair " << s.i + 1 << s.j + 1;
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

// The file's own realisation (order 2) is not passive: its surge and sway pairs have a negative
// damping at zero frequency (Re K̂11(0) = −13.5 m³/s against 0 in the data), so the module
// refuses it with the reason and the way out.
TEST(RadiationFit, FileRealisationOfTheSphereIsNotPassive) {
  REQUIRE_SPHERE();
  std::vector<StateSpacePair> kept;
  for (const auto& s : sphere().bodies[0].state_space)
    if (std::abs(s.C.dot(s.B)) > 1.0) kept.push_back(s);  // without the yaw noise (1e-8)
  const Passivity p = passivity(kept, 5e-4, 100.0);
  EXPECT_LT(p.worst, -0.01);
  EXPECT_LT(p.omega, 0.01);
  EXPECT_LT(response(kept, 1e-4)(0, 0).real(), -10.0);
}
}  // namespace
}  // namespace scn::marine
