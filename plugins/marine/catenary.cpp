// Elastic catenary with seabed contact: equations and the (H, V) solver (see catenary.hpp).
#include "catenary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scn::marine {
namespace {

struct Eval {
  double X = 0, Z = 0;
  double J[4] = {0, 0, 0, 0};  // dX/dH, dX/dV, dZ/dH, dZ/dV
  bool touchdown = false;
  double laid = 0;
};

bool touches(const CatenaryLine& l, double V) { return l.seabed && V < l.weight * l.length; }

// asinh(a) from S = √(1 + a²), already at hand: one logarithm, accurate for small |a|
// (a + S − 1 = |a| + a²/(1 + S)).
double asinh_s(double a, double S) {
  const double x = std::abs(a) + a * a / (1.0 + S);
  return std::copysign(std::log1p(x), a);
}

// asinh(a) − asinh(b) without cancellation when a and b have the same sign.
// amb = a − b, known exactly from the line data (wL/H).
double asinh_diff(double a, double b, double Sa, double Sb, double amb) {
  if (a * b > 0.0) return std::asinh(amb * (a + b) / (a * Sb + b * Sa));
  return asinh_s(a, Sa) - asinh_s(b, Sb);
}

// Geometry and flexibility at (H, V), H > 0, w > 0.
Eval evaluate(const CatenaryLine& l, double H, double V) {
  Eval e;
  const double w = l.weight, L = l.length, EA = l.EA;
  const double a = V / H, Sa = std::sqrt(1.0 + a * a);
  if (touches(l, V)) {
    e.touchdown = true;
    const double Vc = std::max(V, 0.0);
    const double Ls = Vc / w, LB = L - Ls;
    e.laid = LB;
    const double mu = l.friction;
    double Xf = H * LB / EA, dXf_dH = LB / EA, dXf_dV = -H / (w * EA);
    if (mu > 0.0) {
      if (H < mu * w * LB) {  // tension reaches zero before the anchor
        Xf = H * H / (2.0 * mu * w * EA);
        dXf_dH = H / (mu * w * EA);
        dXf_dV = 0.0;
      } else {
        Xf = H * LB / EA - mu * w * LB * LB / (2.0 * EA);
        dXf_dV += mu * LB / EA;
      }
    }
    const double ainv = asinh_s(a, Sa);
    e.X = LB + (H / w) * ainv + H * Ls / EA + Xf;
    e.Z = (H / w) * (a * a / (Sa + 1.0)) + Vc * Vc / (2.0 * EA * w);
    const double one_minus = -a * a / (Sa * (1.0 + Sa));  // 1/Sa − 1
    e.J[0] = (ainv - a / Sa) / w + Ls / EA + dXf_dH;
    e.J[1] = one_minus / w + H / (w * EA) + dXf_dV;
    e.J[2] = one_minus / w;
    e.J[3] = (a / Sa) / w + Vc / (EA * w);
    return e;
  }
  const double b = (V - w * L) / H, Sb = std::sqrt(1.0 + b * b);
  const double s = a + b;  // (a − b) = wL/H exactly
  const double dasinh = asinh_diff(a, b, Sa, Sb, w * L / H);
  e.X = (H / w) * dasinh + H * L / EA;
  e.Z = L * s / (Sa + Sb) + (V * L - 0.5 * w * L * L) / EA;
  const double cross = -(L / H) * s / ((Sa + Sb) * Sa * Sb);  // (1/Sa − 1/Sb)/w
  e.J[0] = (dasinh - a / Sa + b / Sb) / w + L / EA;
  e.J[1] = cross;
  e.J[2] = cross;
  const double g = a * b > 0.0 ? (L / H) * s / ((a * Sb + b * Sa) * Sa * Sb) : (a / Sa - b / Sb) / w;
  e.J[3] = g + L / EA;
  return e;
}

// The solution's reported quantities from a converged (H, V).
void finish(const CatenaryLine& l, double H, double V, CatenarySolution& s) {
  s.H = H;
  s.V = V;
  const double w = l.weight, L = l.length;
  if (touches(l, V)) {
    s.regime = CatenarySolution::Regime::touchdown;
    s.laid_length = L - std::max(V, 0.0) / w;
    s.anchor_H = std::max(H - l.friction * w * s.laid_length, 0.0);
    s.anchor_V = 0.0;
  } else {
    s.regime = CatenarySolution::Regime::suspended;
    s.laid_length = 0.0;
    s.anchor_H = H;
    s.anchor_V = V - w * L;
  }
}

// Weightless line: a straight elastic bar, tension only.
CatenarySolution straight(const CatenaryLine& l, double X, double Z) {
  CatenarySolution s;
  s.regime = CatenarySolution::Regime::straight;
  s.converged = true;
  const double len = std::hypot(X, Z);
  const double T = len > l.length ? l.EA * (len / l.length - 1.0) : 0.0;
  if (len > 0.0) {
    s.H = T * X / len;
    s.V = T * Z / len;
  }
  s.anchor_H = s.H;
  s.anchor_V = s.V;
  return s;
}

// Z = V/w + V²/(2 EA w) solved for V ≥ 0: the vertical hanging part of a slack line.
double vertical_hang(const CatenaryLine& l, double Z) {
  const double r = 2.0 * l.weight * Z / l.EA;
  return l.EA * r / (std::sqrt(1.0 + r) + 1.0);
}

// For fixed H: V with Z(H, V) = Z (Z increases with V), by bracketing and bisection.
double solve_v(const CatenaryLine& l, double H, double Z) {
  const double wL = std::max(l.weight * l.length, 1e-300);
  double lo = l.seabed ? 0.0 : -wL, hi = wL;
  while (!l.seabed && evaluate(l, H, lo).Z > Z) lo = lo * 2.0 - wL;
  while (evaluate(l, H, hi).Z < Z) hi = hi * 2.0 + wL;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * (std::abs(hi) + std::abs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (evaluate(l, H, mid).Z < Z ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double CatenarySolution::tension() const { return std::hypot(H, V); }
double CatenarySolution::anchor_angle() const { return std::atan2(anchor_V, anchor_H); }

std::array<double, 2> catenary_geometry(const CatenaryLine& line, double H, double V) {
  const Eval e = evaluate(line, H, V);
  return {e.X, e.Z};
}

std::array<double, 4> catenary_flexibility(const CatenaryLine& line, double H, double V) {
  const Eval e = evaluate(line, H, V);
  return {e.J[0], e.J[1], e.J[2], e.J[3]};
}

void solve_catenary_in_place(const CatenaryLine& line_in, double X, double Z, CatenarySolution& s, bool warm_start,
                             const CatenaryOptions& o) {
  // The warm start's data, read before s is overwritten.
  const double wH = s.H, wV = s.V, wX = s.X, wZ = s.Z;
  const std::array<double, 4> wJ = s.flexibility;
  const bool warm = warm_start && s.H > 0.0 && s.regime != CatenarySolution::Regime::straight &&
                    s.regime != CatenarySolution::Regime::slack_vertical;
  s = CatenarySolution{};
  // A fairlead at or below the anchor cannot rest a line on the seabed.
  CatenaryLine flat;
  const bool lift = Z <= 0.0 && line_in.seabed;
  if (lift) {
    flat = line_in;
    flat.seabed = false;
  }
  const CatenaryLine& line = lift ? flat : line_in;
  if (line.weight <= 0.0) {
    s = straight(line, X, Z);
    return;
  }
  const double L = line.length, w = line.weight, EA = line.EA;
  const double tol = o.tolerance * L;
  X = std::max(X, 1e-9 * L);

  if (line.seabed) {
    const double V0 = vertical_hang(line, Z);
    if (V0 < w * L && X <= L - V0 / w) {  // too slack to lie straight: hangs vertically
      s.regime = CatenarySolution::Regime::slack_vertical;
      s.V = V0;
      s.laid_length = L - V0 / w;
      s.converged = true;
      return;
    }
  }

  // Cold estimate: Peyrot and Goulois (1979), raised to the elastic tension of a stretched chord.
  auto cold_start = [&](double& H0, double& V0) {
    const double chord2 = X * X + Z * Z;
    const double lambda = L * L <= chord2 ? 0.2 : std::sqrt(3.0 * ((L * L - Z * Z) / (X * X) - 1.0));
    H0 = std::max(std::abs(w * X / (2.0 * lambda)), 1e-6 * w * L);
    V0 = 0.5 * w * (Z / std::tanh(lambda) + L);
    const double chord = std::sqrt(chord2);
    if (chord > L) {
      const double T = EA * (chord / L - 1.0);
      H0 = std::max(H0, T * X / chord);
      V0 = std::max(V0, T * Z / chord + 0.5 * w * L);
    }
  };
  auto residual = [&](const Eval& ev) { return std::max(std::abs(ev.X - X), std::abs(ev.Z - Z)); };
  double H = 0, V = 0;
  Eval e;
  if (warm) {
    H = wH;
    V = wV;
    const auto& J = wJ;
    const double det = J[0] * J[3] - J[1] * J[2];
    if (std::abs(det) > 0.0 && std::isfinite(det)) {  // predict along the previous flexibility
      const double dX = X - wX, dZ = Z - wZ;
      const double Hp = H + (J[3] * dX - J[1] * dZ) / det, Vp = V + (-J[2] * dX + J[0] * dZ) / det;
      if (Hp > 0.5 * H && (!line.seabed || Vp >= 0.0)) {
        H = Hp;
        V = Vp;
      }
    }
    e = evaluate(line, H, V);
    if (residual(e) > 1e-3 * L) {  // far from the previous solution: take the better start
      double Hc = 0, Vc = 0;
      cold_start(Hc, Vc);
      const Eval ec = evaluate(line, Hc, Vc);
      if (residual(ec) < residual(e)) {
        H = Hc;
        V = Vc;
        e = ec;
      }
    }
  } else {
    cold_start(H, V);
    e = evaluate(line, H, V);
  }
  double r0 = e.X - X, r1 = e.Z - Z;
  double norm = residual(e);
  int it = 0;
  bool ok = norm <= tol;
  for (; !ok && it < o.max_iterations; ++it) {
    const double det = e.J[0] * e.J[3] - e.J[1] * e.J[2];
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) break;
    const double dH = -(e.J[3] * r0 - e.J[1] * r1) / det;
    const double dV = -(-e.J[2] * r0 + e.J[0] * r1) / det;
    // A full step this small leaves a residual of second order in it, far below the
    // tolerance: take it without evaluating again.
    if (std::abs(dH) <= 1e-8 * H && std::abs(dV) <= 1e-8 * (H + std::abs(V)) && (!line.seabed || V + dV >= 0.0)) {
      H += dH;
      V += dV;
      ok = true;
      ++it;
      break;
    }
    double alpha = 1.0;
    if (H + dH < 0.1 * H) alpha = 0.9 * H / -dH;  // keep H positive
    bool accepted = false;
    for (int k = 0; k < 30; ++k, alpha *= 0.5) {
      const double Hn = H + alpha * dH;
      double Vn = V + alpha * dV;
      if (line.seabed && Vn < 0.0) Vn = 0.5 * std::max(V, 0.0);
      const Eval en = evaluate(line, Hn, Vn);
      const double n0 = en.X - X, n1 = en.Z - Z, nn = std::max(std::abs(n0), std::abs(n1));
      if (std::isfinite(nn) && nn < norm) {
        H = Hn;
        V = Vn;
        e = en;
        r0 = n0;
        r1 = n1;
        norm = nn;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    ok = norm <= tol;
  }
  s.iterations = it;
  if (ok) {
    s.converged = true;
    s.X = X;
    s.Z = Z;
    s.flexibility = {e.J[0], e.J[1], e.J[2], e.J[3]};
    finish(line, H, V, s);
    return;
  }

  // Fallback: along Z(H, V) = Z, X grows with H; bracket H and bisect.
  s.fallback = true;
  double Hlo = 1e-12 * w * L, Hhi = std::max(H, w * L);
  while (evaluate(line, Hhi, solve_v(line, Hhi, Z)).X < X && Hhi < 1e30) Hhi *= 4.0;
  double Vb = V;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (Hlo + Hhi);
    Vb = solve_v(line, mid, Z);
    const Eval em = evaluate(line, mid, Vb);
    if (std::abs(em.X - X) <= tol && std::abs(em.Z - Z) <= tol) {
      s.converged = true;
      finish(line, mid, Vb, s);
      return;
    }
    (em.X < X ? Hlo : Hhi) = mid;
    if (Hhi - Hlo <= 1e-15 * Hhi) break;
  }
  const double Hb = 0.5 * (Hlo + Hhi);
  Vb = solve_v(line, Hb, Z);
  const Eval eb = evaluate(line, Hb, Vb);
  s.converged = std::abs(eb.X - X) <= 1e3 * tol && std::abs(eb.Z - Z) <= 1e3 * tol;
  finish(line, Hb, Vb, s);
  return;
}

CatenarySolution solve_catenary(const CatenaryLine& line, double X, double Z, const CatenarySolution* warm,
                                const CatenaryOptions& o) {
  CatenarySolution s;
  if (warm) s = *warm;
  solve_catenary_in_place(line, X, Z, s, warm != nullptr, o);
  return s;
}

std::array<double, 4> catenary_stiffness(const CatenaryLine& line, const CatenarySolution& s) {
  using R = CatenarySolution::Regime;
  if (s.regime == R::slack_vertical) return {0.0, 0.0, 0.0, line.weight * line.EA / (line.EA + s.V)};
  if (s.regime == R::straight) {
    const double T = std::hypot(s.H, s.V);
    if (T <= 0.0) return {0.0, 0.0, 0.0, 0.0};
    const double len = line.length * (1.0 + T / line.EA);
    const double ux = s.H / T, uz = s.V / T, ka = line.EA / line.length, kt = T / len;
    return {ka * ux * ux + kt * (1 - ux * ux), (ka - kt) * ux * uz, (ka - kt) * ux * uz, ka * uz * uz + kt * (1 - uz * uz)};
  }
  const Eval e = evaluate(line, s.H, s.V);
  const double det = e.J[0] * e.J[3] - e.J[1] * e.J[2];
  return {e.J[3] / det, -e.J[1] / det, -e.J[2] / det, e.J[0] / det};
}

}  // namespace scn::marine
