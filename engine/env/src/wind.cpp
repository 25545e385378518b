// Wind profiles and the NPD gust field (see scn/env/wind.hpp).
#include "scn/env/wind.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace scn::env {
namespace {

constexpr double kN = 0.468;           // NPD spectrum exponent n
constexpr double kReferenceTime = 3600.0;

double height(double z) { return std::max(z, kMinHeight); }

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("wind: " + what); }

// Uniform in [0, 1) from the 53 high bits: the same numbers on every standard library.
double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

}  // namespace

double npd_profile_coefficient(double U0) { return 5.73e-2 * std::sqrt(1.0 + 0.148 * U0); }

double npd_turbulence_intensity(double U0, double z) {
  return 0.06 * (1.0 + 0.043 * U0) * std::pow(height(z) / 10.0, -0.22);
}

double npd_mean_speed(double U0, double z, double averaging_time) {
  const double zz = height(z);
  return U0 * (1.0 + npd_profile_coefficient(U0) * std::log(zz / 10.0)) *
         (1.0 - 0.41 * npd_turbulence_intensity(U0, zz) * std::log(averaging_time / kReferenceTime));
}

double power_law_speed(double U0, double z, double exponent) { return U0 * std::pow(height(z) / 10.0, exponent); }

double npd_spectrum(double f, double U0, double z) {
  const double zr = height(z) / 10.0, ur = U0 / 10.0;
  const double ft = 172.0 * f * std::pow(zr, 2.0 / 3.0) * std::pow(ur, -0.75);
  return 320.0 * ur * ur * std::pow(zr, 0.45) / std::pow(1.0 + std::pow(ft, kN), 5.0 / (3.0 * kN));
}

void validate(const WindSpec& s) {
  if (!std::isfinite(s.speed) || s.speed < 0.0)
    bad("speed = " + std::to_string(s.speed) + " m/s: give a mean speed at 10 m of 0 m/s or more");
  if (!std::isfinite(s.heading)) bad("heading is not a finite angle");
  if (s.profile == WindSpec::Profile::power_law && !(s.exponent >= 0.0 && s.exponent < 1.0))
    bad("power-law exponent = " + std::to_string(s.exponent) + ": expected 0 ≤ α < 1 (0.11 to 0.14 over the sea)");
  if (!(s.averaging_time > 0.0 && s.averaging_time <= kReferenceTime))
    bad("averaging_time = " + std::to_string(s.averaging_time) + " s: expected 0 s < T ≤ 3600 s");
  if (s.gust && s.averaging_time != kReferenceTime)
    bad("a gusting wind takes the 1-hour mean (averaging_time = 3600 s), got " + std::to_string(s.averaging_time) +
        " s: the spectrum supplies the gusts");
  if (s.gust && (s.components < 1 || s.components > 100000))
    bad("components = " + std::to_string(s.components) + ": expected 1 to 100000 harmonics");
}

ProfileWindField::ProfileWindField(const WindSpec& spec, double level)
    : spec_(spec), level_(level), cos_h_(std::cos(spec.heading)), sin_h_(std::sin(spec.heading)) {
  validate(spec_);
  if (!spec_.gust) return;
  std::mt19937_64 rng(spec_.seed);
  const int n = spec_.components;
  const double ratio = std::log(kGustMaxFrequency / kGustMinFrequency) / n;
  const double scale = std::pow(spec_.speed / 10.0, -0.75);
  harmonics_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double lo = kGustMinFrequency * std::exp(ratio * i), hi = kGustMinFrequency * std::exp(ratio * (i + 1));
    Harmonic h;
    h.width = hi - lo;
    h.frequency = lo + uniform(rng) * h.width;
    h.phase = 2.0 * std::numbers::pi * uniform(rng);
    harmonics_.push_back(h);
    ftilde_n_.push_back(std::pow(172.0 * h.frequency * scale, kN));
    omega_.push_back(2.0 * std::numbers::pi * h.frequency);
  }
}

double ProfileWindField::mean_speed(double z) const {
  const double U0 = spec_.speed;
  switch (spec_.profile) {
    case WindSpec::Profile::npd: return npd_mean_speed(U0, z, spec_.gust ? kReferenceTime : spec_.averaging_time);
    case WindSpec::Profile::power_law: return power_law_speed(U0, z, spec_.exponent);
    case WindSpec::Profile::none: break;
  }
  return 0.0;
}

double ProfileWindField::gust(double z, double t) const {
  if (harmonics_.empty()) return 0.0;
  const double zr = height(z) / 10.0, ur = spec_.speed / 10.0;
  const double hz = std::pow(zr, 2.0 * kN / 3.0);            // (z/10)^(2n/3)
  const double s0 = 320.0 * ur * ur * std::pow(zr, 0.45);    // S at f̃ = 0
  const double e = -5.0 / (3.0 * kN);
  double u = 0.0;
  for (std::size_t i = 0; i < harmonics_.size(); ++i) {
    const double S = s0 * std::pow(1.0 + ftilde_n_[i] * hz, e);
    u += std::sqrt(2.0 * S * harmonics_[i].width) * std::cos(omega_[i] * t + harmonics_[i].phase);
  }
  return u;
}

double ProfileWindField::speed(double z, double t) const { return mean_speed(z) + gust(z, t); }

plugin::Point3 ProfileWindField::velocity(const plugin::Point3& p, double t) const {
  const double U = speed(p[2] - level_, t);
  return {U * cos_h_, U * sin_h_, 0.0};
}

std::shared_ptr<const plugin::WindField> make_wind_field(const WindSpec& spec, double level) {
  validate(spec);
  if (spec.profile == WindSpec::Profile::none || spec.speed == 0.0) return nullptr;
  return std::make_shared<const ProfileWindField>(spec, level);
}

}  // namespace scn::env
