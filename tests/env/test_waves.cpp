// Waves against closed forms: the dispersion relation's limits and exact root, Airy theory's
// free-surface conditions, the spectra's zeroth moment, determinism; environment checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include <scn/env/spec.hpp>
#include <scn/env/waves.hpp>

namespace scn::env {
namespace {

constexpr double g = 9.80665;
constexpr double pi = std::numbers::pi;

TEST(Dispersion, DeepWaterIsOmegaSquaredOverG) {
  for (double T : {2.0, 8.0, 20.0}) {
    const double w = 2 * pi / T;
    EXPECT_DOUBLE_EQ(wavenumber(w, std::numeric_limits<double>::infinity(), g), w * w / g);
    EXPECT_NEAR(wavenumber(w, 5000.0, g), w * w / g, 1e-12 * w * w / g);
  }
}

TEST(Dispersion, ShallowWaterIsOmegaOverSqrtGh) {
  // kh ≪ 1: ω = k √(g h) (1 − (kh)²/6 + …).
  const double h = 1.0, w = 2 * pi / 200.0;
  const double k = wavenumber(w, h, g);
  const double k_shallow = w / std::sqrt(g * h);
  EXPECT_NEAR(k / k_shallow, 1.0 + std::pow(k_shallow * h, 2) / 6.0, 1e-8);
}

TEST(Dispersion, RootIsExact) {
  for (double h : {0.5, 3.0, 30.0, 200.0})
    for (double T : {1.0, 4.0, 8.0, 15.0, 30.0}) {
      const double w = 2 * pi / T;
      const double k = wavenumber(w, h, g);
      EXPECT_NEAR(g * k * std::tanh(k * h), w * w, 1e-12 * w * w) << "h = " << h << ", T = " << T;
    }
}

TEST(AiryWaves, SatisfyTheLinearFreeSurfaceConditions) {
  // Regular wave, 30 m depth: η(0,0,0) = a cos φ; at z = 0, w = ∂η/∂t and p_dyn = ρ g η;
  // at the seabed w = 0; the acceleration is the time derivative of the velocity.
  const double H = 2.0, T = 8.0, h = 30.0, beta = pi / 6, phi = 0.4, rho = 1025.0;
  AiryWaveField f(regular_components(H, T, beta, phi, h, g), 0.0, h, rho, g);
  EXPECT_NEAR(f.elevation(0, 0, 0), H / 2 * std::cos(phi), 1e-14);
  const double dt = 1e-5;
  for (double t : {0.3, 1.7, 5.2}) {
    const double x = 12.0, y = -4.0;
    const double deta_dt = (f.elevation(x, y, t + dt) - f.elevation(x, y, t - dt)) / (2 * dt);
    EXPECT_NEAR(f.velocity({x, y, 0.0}, t)[2], deta_dt, 1e-8);
    EXPECT_NEAR(f.dynamic_pressure({x, y, -1e-12}, t), rho * g * f.elevation(x, y, t), 1e-6);
    EXPECT_NEAR(f.velocity({x, y, -h}, t)[2], 0.0, 1e-14);
    const auto a = f.acceleration({x, y, -7.0}, t);
    const auto up = f.velocity({x, y, -7.0}, t + dt), um = f.velocity({x, y, -7.0}, t - dt);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], (up[i] - um[i]) / (2 * dt), 1e-7);
    // Horizontal velocity points along the heading.
    const auto u = f.velocity({x, y, -2.0}, t);
    EXPECT_NEAR(u[0] * std::sin(beta) - u[1] * std::cos(beta), 0.0, 1e-14);
  }
  // Above the crest nothing moves.
  EXPECT_EQ(f.velocity({0, 0, 5.0}, 0.0)[0], 0.0);
}

TEST(AiryWaves, DeepWaterDecayIsExponential) {
  const double T = 6.0, w = 2 * pi / T, k = w * w / g;
  AiryWaveField f(regular_components(1.0, T, 0, 0, std::numeric_limits<double>::infinity(), g), 0, std::numeric_limits<double>::infinity(), 1025, g);
  const double z = -3.0;
  EXPECT_NEAR(f.velocity({0, 0, z}, 0.0)[0], 0.5 * w * std::exp(k * z), 1e-14);
}

TEST(Spectra, PiersonMoskowitzIntegratesToHsSquaredOver16) {
  // ∫ S_PM dω = Hs²/16 exactly (substitute s = (ω_p/ω)⁴).
  const double hs = 2.0, tp = 8.0;
  double m0 = 0.0;
  const double dw = 1e-4;
  for (double w = dw / 2; w < 30.0; w += dw) m0 += jonswap_density(w, hs, tp, 1.0) * dw;
  EXPECT_NEAR(m0, hs * hs / 16, 1e-6);
  // With γ = 3.3 the normalisation A_γ = 1 − 0.287 ln γ is DNV's approximation (within 1 %).
  double m0j = 0.0;
  for (double w = dw / 2; w < 30.0; w += dw) m0j += jonswap_density(w, hs, tp, 3.3) * dw;
  EXPECT_NEAR(m0j / (hs * hs / 16), 1.0, 0.01);
}

TEST(Spectra, DiscreteJonswapCarriesHsSquaredOver16AndFollowsTheDensity) {
  const double hs = 2.0, tp = 8.0, gamma = 3.3;
  const auto c = jonswap_components(hs, tp, gamma, 0.5, 7, 200, 30.0, g);
  ASSERT_EQ(c.size(), 200u);
  double m0 = 0.0;
  for (const auto& x : c) m0 += x.amplitude * x.amplitude / 2;
  EXPECT_NEAR(m0, hs * hs / 16, 1e-12);
  // a_i² / (2 Δω) follows S(ω_i) up to the common normalisation factor (≈ 1).
  const double dw = (5.0 - 0.5) * 2 * pi / tp / 200;
  for (const auto& x : c) {
    EXPECT_NEAR(x.amplitude * x.amplitude / (2 * dw), jonswap_density(x.omega, hs, tp, gamma),
                0.02 * jonswap_density(2 * pi / tp, hs, tp, gamma));
    EXPECT_NEAR(g * x.wavenumber * std::tanh(x.wavenumber * 30.0), x.omega * x.omega, 1e-12 * x.omega * x.omega);
    EXPECT_EQ(x.heading, 0.5);
  }
  // Frequencies are strictly increasing, one per bin.
  for (std::size_t i = 1; i < c.size(); ++i) EXPECT_GT(c[i].omega, c[i - 1].omega);
}

TEST(Spectra, VarianceOfTheSynthesisedElevationIsHsSquaredOver16) {
  // Three hours sampled every 0.25 s: the record's variance equals m0 within sampling error.
  const double hs = 2.0, tp = 8.0;
  AiryWaveField f(jonswap_components(hs, tp, 3.3, 0.0, 7, 200, 30.0, g), 0.0, 30.0, 1025.0, g);
  double s = 0, s2 = 0;
  int n = 0;
  for (double t = 0; t < 3 * 3600.0; t += 0.25, ++n) {
    const double e = f.elevation(3.0, 1.0, t);
    s += e;
    s2 += e * e;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(var / (hs * hs / 16), 1.0, 0.03);
}

// The vectorisable cosine of the batch elevations against std::cos, over many periods.
TEST(AiryWaves, FastCosineEqualsTheLibraryCosine) {
  double worst = 0.0;
  for (double x = -2.0e4; x <= 2.0e4; x += 0.7071) worst = std::max(worst, std::abs(fast_cos(x) - std::cos(x)));
  for (double x = -7.0; x <= 7.0; x += 1e-4) worst = std::max(worst, std::abs(fast_cos(x) - std::cos(x)));
  EXPECT_LT(worst, 2e-15);
}

// The batch elevations (the hydrostatic module's fast path) equal elevation() point by point,
// also late in a long run and for waves from two headings.
TEST(AiryWaves, BatchElevationsEqualThePointwiseOnes) {
  auto comps = jonswap_components(2.0, 8.0, 3.3, 0.3, 11, 100, 30.0, g);
  auto other = jonswap_components(1.0, 5.0, 1.0, -1.2, 12, 20, 30.0, g);
  comps.insert(comps.end(), other.begin(), other.end());
  const AiryWaveField f(comps, 0.0, 30.0, 1025.0, g);
  std::vector<double> x, y, eta(37);
  for (int i = 0; i < 37; ++i) x.push_back(-60.0 + 3.3 * i), y.push_back(25.0 - 1.7 * i);
  for (double t : {0.0, 3.7, 611.0, 3599.9}) {
    f.elevations(x.data(), y.data(), x.size(), t, eta.data());
    for (std::size_t i = 0; i < x.size(); ++i)
      EXPECT_NEAR(eta[i], f.elevation(x[i], y[i], t), 1e-12 * f.max_elevation()) << t << " " << i;
  }
}

TEST(Spectra, SameSeedSameBytesOtherSeedOtherSea) {
  const auto a = jonswap_components(2.0, 8.0, 3.3, 0.0, 7, 100, 30.0, g);
  const auto b = jonswap_components(2.0, 8.0, 3.3, 0.0, 7, 100, 30.0, g);
  const auto c = jonswap_components(2.0, 8.0, 3.3, 0.0, 8, 100, 30.0, g);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(a[0])), 0);
}

TEST(Environment, BuildsTheWaveFieldFromTheSpec) {
  SeaSpec sea;
  sea.present = true;
  sea.depth = 30;
  sea.level = 1.5;
  sea.waves.kind = WaveSpec::Kind::regular;
  sea.waves.height = 2;
  sea.waves.period = 8;
  const plugin::Environment env = build_environment(sea, AirSpec{}, 9.81);
  ASSERT_TRUE(env.sea.waves);
  EXPECT_EQ(env.gravity, 9.81);
  EXPECT_EQ(env.sea.level, 1.5);
  EXPECT_NEAR(env.sea.waves->elevation(0, 0, 0), 1.0, 1e-15);
  EXPECT_FALSE(build_environment(SeaSpec{}, AirSpec{}).sea.present);
  sea.waves = WaveSpec{};
  EXPECT_FALSE(build_environment(sea, AirSpec{}).sea.waves);  // calm
}

std::string message_of(const SeaSpec& sea, const AirSpec& air = {}) {
  try {
    (void)build_environment(sea, air);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(Environment, RejectsBadSpecsWithClearMessages) {
  SeaSpec sea;
  sea.present = true;
  sea.depth = -3;
  EXPECT_EQ(message_of(sea), "sea: 'depth' must be > 0 m (or left out for deep water), got -3 m");
  sea.depth = 30;
  sea.density = 0;
  EXPECT_EQ(message_of(sea), "sea: 'density' must be > 0 kg/m^3, got 0 kg/m^3");
  sea.density = 1025;
  sea.waves.kind = WaveSpec::Kind::jonswap;
  sea.waves.height = 2;
  sea.waves.period = 8;
  sea.waves.gamma = 12;
  EXPECT_EQ(message_of(sea), "sea: waves = jonswap(...): 'gamma' must lie in [1, 7], got 12");
  sea.waves.gamma = 3.3;
  sea.waves.period = 0;
  EXPECT_EQ(message_of(sea), "sea: waves = jonswap(...): 'tp' must be > 0 s, got 0 s");
  sea.waves.kind = WaveSpec::Kind::regular;
  sea.waves.height = 20;
  sea.waves.period = 4;
  EXPECT_NE(message_of(sea).find("steeper than the breaking limit H/L = 1/7"), std::string::npos);
  AirSpec air;
  air.density = -1;
  EXPECT_EQ(message_of(SeaSpec{}, air), "air: 'density' must be >= 0 kg/m^3, got -1 kg/m^3");
}

}  // namespace
}  // namespace scn::env
