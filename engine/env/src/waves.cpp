// Airy wave field, dispersion relation and spectra (equations in waves.hpp).
#include "scn/env/waves.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace scn::env {

using Component = plugin::WaveField::Component;

double wavenumber(double omega, double depth, double gravity) {
  if (!(omega > 0) || !(gravity > 0) || !(depth > 0))
    throw std::invalid_argument("wavenumber: needs ω > 0, g > 0 and a depth > 0");
  const double k0 = omega * omega / gravity;  // deep water
  if (std::isinf(depth) || k0 * depth > 40.0) return k0;  // tanh(kh) = 1 to machine precision
  double k = k0 / std::sqrt(std::tanh(k0 * depth));     // Eckart's approximation
  for (int it = 0; it < 100; ++it) {
    const double th = std::tanh(k * depth);
    const double f = gravity * k * th - omega * omega;
    const double df = gravity * (th + k * depth * (1.0 - th * th));
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) <= 1e-12 * k) return k;
  }
  return k;
}

double jonswap_density(double omega, double hs, double tp, double gamma) {
  if (omega <= 0) return 0.0;
  const double wp = 2.0 * std::numbers::pi / tp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double r = wp / omega;
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) * std::exp(-1.25 * std::pow(r, 4));
  const double peak = std::pow(gamma, std::exp(-(omega - wp) * (omega - wp) / (2.0 * sigma * sigma * wp * wp)));
  return (1.0 - 0.287 * std::log(gamma)) * pm * peak;
}

std::vector<Component> regular_components(double height, double period, double heading, double phase, double depth,
                                          double gravity) {
  Component c;
  c.amplitude = height / 2.0;
  c.omega = 2.0 * std::numbers::pi / period;
  c.wavenumber = wavenumber(c.omega, depth, gravity);
  c.heading = heading;
  c.phase = phase;
  return {c};
}

std::vector<Component> jonswap_components(double hs, double tp, double gamma, double heading, std::uint64_t seed,
                                          int components, double depth, double gravity) {
  const double wp = 2.0 * std::numbers::pi / tp;
  const double w_lo = 0.5 * wp, w_hi = 5.0 * wp;
  const double dw = (w_hi - w_lo) / components;
  std::mt19937_64 rng(seed);
  auto draw = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1)
  std::vector<Component> out(static_cast<std::size_t>(components));
  double m0 = 0.0;
  for (int i = 0; i < components; ++i) {
    Component& c = out[static_cast<std::size_t>(i)];
    const double u = draw();
    const double v = draw();
    c.omega = w_lo + (i + u) * dw;
    c.amplitude = std::sqrt(2.0 * jonswap_density(c.omega, hs, tp, gamma) * dw);
    c.wavenumber = wavenumber(c.omega, depth, gravity);
    c.heading = heading;
    c.phase = 2.0 * std::numbers::pi * v;
    m0 += 0.5 * c.amplitude * c.amplitude;
  }
  const double scale = m0 > 0 ? std::sqrt(hs * hs / 16.0 / m0) : 0.0;
  for (Component& c : out) c.amplitude *= scale;
  return out;
}

AiryWaveField::AiryWaveField(std::vector<Component> components, double level, double depth, double density,
                             double gravity)
    : components_(std::move(components)), level_(level), depth_(depth), density_(density), gravity_(gravity) {
  for (const Component& c : components_) {
    cos_b_.push_back(std::cos(c.heading));
    sin_b_.push_back(std::sin(c.heading));
    amplitude_sum_ += std::abs(c.amplitude);
    amp_.push_back(c.amplitude);
    kx_.push_back(c.wavenumber * std::cos(c.heading));
    ky_.push_back(c.wavenumber * std::sin(c.heading));
    omega_.push_back(c.omega);
    phase_.push_back(c.phase);
  }
}

void AiryWaveField::elevations(const double* x, const double* y, std::size_t n, double t, double* eta) const {
  // Components outside, points inside: no reduction in the inner loop, so it vectorises, and
  // each point sums its components in the order elevation() does.
  const double* __restrict px = x;
  const double* __restrict py = y;
  double* __restrict pe = eta;
  for (std::size_t i = 0; i < n; ++i) pe[i] = 0.0;
  for (std::size_t c = 0; c < amp_.size(); ++c) {
    const double a = amp_[c], kx = kx_[c], ky = ky_[c], th = phase_[c] - omega_[c] * t;
    for (std::size_t i = 0; i < n; ++i) pe[i] += a * fast_cos(px[i] * kx + py[i] * ky + th);
  }
}

double AiryWaveField::elevation(double x, double y, double t) const {
  double eta = 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    eta += c.amplitude * std::cos(c.wavenumber * (x * cos_b_[i] + y * sin_b_[i]) - c.omega * t + c.phase);
  }
  return eta;
}

AiryWaveField::Depth AiryWaveField::ratios(const Component& c, double zeta) const {
  // cosh(k(ζ+h))/sinh(kh) etc. written with decaying exponentials: no overflow at large kh.
  const double k = c.wavenumber;
  const double e1 = std::exp(k * zeta);
  const double e2 = std::isinf(depth_) ? 0.0 : std::exp(-k * (zeta + 2.0 * depth_));
  const double e3 = std::isinf(depth_) ? 0.0 : std::exp(-2.0 * k * depth_);
  return {(e1 + e2) / (1.0 - e3), (e1 - e2) / (1.0 - e3), (e1 + e2) / (1.0 + e3)};
}

bool AiryWaveField::kinematic_zeta(const plugin::Point3& p, double t, double& zeta) const {
  zeta = p[2] - level_;
  if (zeta > 0.0) {
    if (zeta > elevation(p[0], p[1], t)) return false;
    zeta = 0.0;
  }
  if (zeta < -depth_) zeta = -depth_;
  return true;
}

plugin::Point3 AiryWaveField::velocity(const plugin::Point3& p, double t) const {
  double zeta = 0;
  if (!kinematic_zeta(p, t, zeta)) return {0, 0, 0};
  plugin::Point3 u{0, 0, 0};
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    const double th = c.wavenumber * (p[0] * cos_b_[i] + p[1] * sin_b_[i]) - c.omega * t + c.phase;
    const Depth r = ratios(c, zeta);
    const double uh = c.amplitude * c.omega * r.ch_sh * std::cos(th);
    u[0] += uh * cos_b_[i];
    u[1] += uh * sin_b_[i];
    u[2] += c.amplitude * c.omega * r.sh_sh * std::sin(th);
  }
  return u;
}

plugin::Point3 AiryWaveField::acceleration(const plugin::Point3& p, double t) const {
  double zeta = 0;
  if (!kinematic_zeta(p, t, zeta)) return {0, 0, 0};
  plugin::Point3 a{0, 0, 0};
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    const double th = c.wavenumber * (p[0] * cos_b_[i] + p[1] * sin_b_[i]) - c.omega * t + c.phase;
    const Depth r = ratios(c, zeta);
    const double w2 = c.amplitude * c.omega * c.omega;
    const double ah = w2 * r.ch_sh * std::sin(th);
    a[0] += ah * cos_b_[i];
    a[1] += ah * sin_b_[i];
    a[2] -= w2 * r.sh_sh * std::cos(th);
  }
  return a;
}

double AiryWaveField::dynamic_pressure(const plugin::Point3& p, double t) const {
  double zeta = 0;
  if (!kinematic_zeta(p, t, zeta)) return 0.0;
  double pd = 0.0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    const double th = c.wavenumber * (p[0] * cos_b_[i] + p[1] * sin_b_[i]) - c.omega * t + c.phase;
    pd += c.amplitude * ratios(c, zeta).ch_ch * std::cos(th);
  }
  return density_ * gravity_ * pd;
}

}  // namespace scn::env
