#include "radiation_fit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace scn::marine {
namespace {

using cd = std::complex<double>;
constexpr int kPassivityGrid = 600;
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// A fit in modal form on the frequency scale ws: poles p' (one per real pole, one of each
/// complex pair with Im > 0) and real coefficients c (one per real pole, two per pair: the
/// residue r' = c₁ + i c₂ of p', its conjugate for p̄'), so K̂(iω) = Σ r'/(iω/ws − p') (+ c.c.).
struct Modal {
  std::vector<cd> poles;
  Eigen::VectorXd coef;
};

int columns(const std::vector<cd>& poles) {
  int n = 0;
  for (const cd& p : poles) n += p.imag() > 0.0 ? 2 : 1;
  return n;
}

/// The basis functions of the modal form at s (normalised): 1/(s − p) for a real pole;
/// 1/(s − p) + 1/(s − p̄) and i/(s − p) − i/(s − p̄) for a pair.
void basis(const std::vector<cd>& poles, cd s, Eigen::VectorXcd& phi) {
  phi.resize(columns(poles));
  int c = 0;
  for (const cd& p : poles) {
    if (p.imag() > 0.0) {
      const cd a = 1.0 / (s - p), b = 1.0 / (s - std::conj(p));
      phi(c++) = a + b;
      phi(c++) = cd(0, 1) * (a - b);
    } else {
      phi(c++) = 1.0 / (s - p.real());
    }
  }
}

cd evaluate(const Modal& m, cd s) {
  Eigen::VectorXcd phi;
  basis(m.poles, s, phi);
  return (phi.transpose() * m.coef.cast<cd>())(0);
}

/// Sanathanan–Koerner: the common denominator Q (monic, degree n) of the entries' P_e/Q with
/// P_e(0) = 0, deg P_e = n − 1, by weighted linear least squares iterated with weights
/// 1/|Q_prev|; each entry's rows scaled by its peak so that small couplings count as much as
/// the diagonal. Returns the roots of Q, reflected into the left half-plane.
std::optional<std::vector<cd>> sk_poles(const std::vector<double>& nu, const std::vector<std::vector<cd>>& H,
                                        const std::vector<double>& peak, int n) {
  // Each entry's numerator is eliminated by a QR of its own rows [P_e | Q_e | b_e]: the rows of R
  // below the numerator's columns are the entry's equations for the shared denominator, stacked
  // over the entries (the "fast" formulation of vector fitting): the cost grows with the number
  // of entries, not with its cube.
  const int K = static_cast<int>(nu.size()), E = static_cast<int>(H.size()), np = n - 1, nc = np + n + 1;
  if (2 * K < nc) return std::nullopt;
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(K), a = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::MatrixXd> M(static_cast<size_t>(E), Eigen::MatrixXd(2 * K, nc));
  Eigen::MatrixXd S(E * n, n + 1);
  std::vector<cd> pw(static_cast<size_t>(n) + 1);
  for (int it = 0; it < 30; ++it) {
    Eigen::VectorXd qnorm = Eigen::VectorXd::Zero(n);  // the denominator's columns over all entries
    for (int e = 0; e < E; ++e) {
      Eigen::MatrixXd& Me = M[static_cast<size_t>(e)];
      for (int k = 0; k < K; ++k) {
        const cd s(0.0, nu[static_cast<size_t>(k)]);
        cd sm = 1.0;
        for (int m = 0; m <= n; ++m, sm *= s) pw[static_cast<size_t>(m)] = sm;
        const double wk = weight(k) / peak[static_cast<size_t>(e)];
        const cd h = H[static_cast<size_t>(e)][static_cast<size_t>(k)];
        for (int m = 1; m <= np; ++m) {
          const cd v = wk * pw[static_cast<size_t>(m)];
          Me(2 * k, m - 1) = v.real();
          Me(2 * k + 1, m - 1) = v.imag();
        }
        for (int m = 0; m < n; ++m) {
          const cd v = -wk * h * pw[static_cast<size_t>(m)];
          Me(2 * k, np + m) = v.real();
          Me(2 * k + 1, np + m) = v.imag();
        }
        const cd r = wk * h * pw[static_cast<size_t>(n)];
        Me(2 * k, np + n) = r.real();
        Me(2 * k + 1, np + n) = r.imag();
      }
      qnorm += Me.middleCols(np, n).colwise().squaredNorm().transpose();
    }
    Eigen::VectorXd qscale = qnorm.cwiseSqrt();
    for (int m = 0; m < n; ++m)
      if (!(qscale(m) > 0.0)) qscale(m) = 1.0;
    for (int e = 0; e < E; ++e) {
      Eigen::MatrixXd& Me = M[static_cast<size_t>(e)];
      for (int c = 0; c < np; ++c) {
        const double nrm = Me.col(c).norm();
        if (nrm > 0.0) Me.col(c) /= nrm;
      }
      Me.middleCols(np, n) = Me.middleCols(np, n) * qscale.cwiseInverse().asDiagonal();
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Me);
      S.middleRows(e * n, n) = qr.matrixQR().block(np, np, n, n + 1).triangularView<Eigen::Upper>();
    }
    const Eigen::VectorXd y = S.leftCols(n).colPivHouseholderQr().solve(S.col(n));
    const Eigen::VectorXd a_new = y.cwiseQuotient(qscale);
    if (!a_new.allFinite()) return std::nullopt;
    const double change = (a_new - a).norm() / std::max(1.0, a_new.norm());
    a = a_new;
    for (int k = 0; k < K; ++k) {
      const cd s(0.0, nu[static_cast<size_t>(k)]);
      cd q = 1.0;  // Horner on the monic Q
      for (int m = n - 1; m >= 0; --m) q = q * s + a(m);
      weight(k) = 1.0 / std::max(std::abs(q), 1e-300);
    }
    if (change < 1e-10) break;
  }
  Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r + 1 < n; ++r) comp(r, r + 1) = 1.0;
  comp.row(n - 1) = -a.transpose();
  const Eigen::VectorXcd roots = comp.eigenvalues();
  std::vector<cd> poles;
  for (int r = 0; r < n; ++r) {
    cd p = roots(r);
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag())) return std::nullopt;
    if (p.real() >= 0.0) p = cd(-std::max(std::abs(p.real()), 1e-3 * std::abs(p)), p.imag());  // reflect
    if (p.imag() < -1e-9 * std::abs(p)) continue;  // kept through its conjugate
    if (std::abs(p.imag()) <= 1e-9 * std::abs(p)) p = cd(p.real(), 0.0);
    poles.push_back(p);
  }
  return poles;
}

/// The coefficients for fixed poles by least squares under the constraint K̂(0) = 0.
bool fit_residues(const std::vector<double>& nu, const std::vector<cd>& H, Modal& m) {
  const int K = static_cast<int>(nu.size()), nc = columns(m.poles);
  if (nc < 2) return false;
  Eigen::MatrixXd M(2 * K, nc);
  Eigen::VectorXd rhs(2 * K);
  Eigen::VectorXcd phi;
  for (int k = 0; k < K; ++k) {
    basis(m.poles, cd(0.0, nu[k]), phi);
    M.row(2 * k) = phi.real().transpose();
    M.row(2 * k + 1) = phi.imag().transpose();
    rhs(2 * k) = H[static_cast<size_t>(k)].real();
    rhs(2 * k + 1) = H[static_cast<size_t>(k)].imag();
  }
  basis(m.poles, cd(0.0, 0.0), phi);  // real at s = 0
  const Eigen::VectorXd c0 = phi.real();
  // x = N y with N an orthonormal basis of c0's null space.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(c0);
  const Eigen::MatrixXd N = Eigen::MatrixXd(qr.householderQ()).rightCols(nc - 1);
  const Eigen::VectorXd y = (M * N).colPivHouseholderQr().solve(rhs);
  m.coef = N * y;
  return m.coef.allFinite();
}

/// Real modal blocks in physical frequency: a pole p = ws p' with residue r = ws r'.
StateSpacePair realise(const Modal& m, double ws, int i, int j) {
  const int n = columns(m.poles);
  StateSpacePair s;
  s.i = i;
  s.j = j;
  s.A = Eigen::MatrixXd::Zero(n, n);
  s.B = Eigen::VectorXd::Zero(n);
  s.C = Eigen::RowVectorXd::Zero(n);
  int c = 0;
  for (const cd& pn : m.poles) {
    const cd p = ws * pn;
    if (pn.imag() > 0.0) {
      // r/(s − p) + r̄/(s − p̄) = (2 Re r · s − 2 Re(r p̄)) / (s² − 2 Re p · s + |p|²)
      const cd r = ws * cd(m.coef(c), m.coef(c + 1));
      s.A(c, c + 1) = 1.0;
      s.A(c + 1, c) = -std::norm(p);
      s.A(c + 1, c + 1) = 2.0 * p.real();
      s.B(c + 1) = 1.0;
      s.C(c) = -2.0 * (r * std::conj(p)).real();
      s.C(c + 1) = 2.0 * r.real();
      c += 2;
    } else {
      s.A(c, c) = p.real();
      s.B(c) = 1.0;
      s.C(c) = ws * m.coef(c);
      ++c;
    }
  }
  return s;
}

cd pair_response(const StateSpacePair& s, double w) {
  const Eigen::MatrixXcd M = cd(0.0, w) * Eigen::MatrixXcd::Identity(s.A.rows(), s.A.rows()) - s.A.cast<cd>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(s.B.cast<cd>());
  return (s.C.cast<cd>() * x)(0) + s.D;
}

std::vector<double> log_grid(double lo, double hi, int n) {
  std::vector<double> g(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) g[static_cast<size_t>(k)] = lo * std::pow(hi / lo, k / (n - 1.0));
  return g;
}

std::string pair_name(int i, int j) { return "K" + std::to_string(i + 1) + std::to_string(j + 1); }

}  // namespace

Mat66c radiation_response(const BemBody& b, double w, size_t k) {
  Mat66c H;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      H(i, j) = cd(b.damping[k](i, j) * w, w * (b.added_mass[k](i, j) - b.added_mass_inf(i, j)));
  return H;
}

Mat66c response(const std::vector<StateSpacePair>& pairs, double w) {
  Mat66c H = Mat66c::Zero();
  for (const auto& s : pairs) H(s.i, s.j) += pair_response(s, w);
  return H;
}

Passivity passivity(const std::vector<StateSpacePair>& pairs, double w_lo, double w_hi) {
  Passivity out;
  std::vector<double> grid = log_grid(w_lo, w_hi, kPassivityGrid);
  std::vector<Mat66c> Hs;
  double hmax = 0.0;
  for (double w : grid) {
    Hs.push_back(response(pairs, w));
    hmax = std::max(hmax, Hs.back().cwiseAbs().maxCoeff());
  }
  out.worst = 0.0;
  for (size_t k = 0; k < grid.size(); ++k) {
    const Mat66c herm = 0.5 * (Hs[k] + Hs[k].adjoint());
    Eigen::SelfAdjointEigenSolver<Mat66c> es(herm);
    const double lmin = es.eigenvalues()(0) / (hmax > 0.0 ? hmax : 1.0);
    if (lmin < out.worst) {
      out.worst = lmin;
      out.omega = grid[k];
      es.eigenvectors().col(0).cwiseAbs().maxCoeff(&out.dof);
    }
  }
  return out;
}

namespace {

/// The fit of the data (w, H) in one band: every group of coupled degrees of freedom on shared poles.
RadiationFit fit_band(const BemData& data, const std::vector<double>& w, const std::vector<Mat66c>& H,
                      double tolerance, int max_order) {
  Eigen::Matrix<double, 6, 6> peak = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& h : H) peak = peak.cwiseMax(h.cwiseAbs());
  const double hmax = peak.maxCoeff();
  const auto significant = [&](int i, int j) { return peak(i, j) > 1e-6 * hmax; };
  // Degrees of freedom coupled by a kernel form a group; a group's entries share their poles,
  // so that a linear relation between entries (a rank-one block, as for forces through one
  // point) holds in the fit too and the block's passivity rests on its diagonal.
  std::array<int, 6> group{0, 1, 2, 3, 4, 5};
  const auto root = [&](int d) {
    while (group[static_cast<size_t>(d)] != d) d = group[static_cast<size_t>(d)];
    return d;
  };
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (i != j && significant(i, j)) group[static_cast<size_t>(root(i))] = root(j);
  const std::vector<double> grid = log_grid(w.front() / 100.0, 10.0 * w.back(), kPassivityGrid);
  RadiationFit out;
  for (int g = 0; g < 6; ++g) {
    if (root(g) != g) continue;
    std::vector<int> dofs;
    for (int d = 0; d < 6; ++d)
      if (root(d) == g && significant(d, d)) dofs.push_back(d);
    std::vector<std::pair<int, int>> entries;
    std::vector<std::vector<cd>> h;
    std::vector<double> pk;
    double w_peak = w.front(), top = 0.0;
    for (int i : dofs)
      for (int j : dofs) {
        if (!significant(i, j)) continue;
        entries.emplace_back(i, j);
        h.emplace_back(w.size());
        for (size_t k = 0; k < w.size(); ++k) {
          h.back()[k] = H[k](i, j);
          if (std::abs(h.back()[k]) > top) {
            top = std::abs(h.back()[k]);
            w_peak = w[k];
          }
        }
        pk.push_back(peak(i, j));
      }
    if (entries.empty()) continue;
    // Normalised frequency ν = ω / ω_peak keeps the powers of s near one.
    std::vector<double> nu(w.size()), check(grid.size());
    for (size_t k = 0; k < w.size(); ++k) nu[k] = w[k] / w_peak;
    for (size_t k = 0; k < grid.size(); ++k) check[k] = grid[k] / w_peak;
    struct Candidate {
      std::vector<Modal> modal;
      std::vector<double> error;
      double worst = 0.0, shift = 0.0, corner = 0.0;  // compensator D s/(s + ω_c), normalised
    };
    std::optional<Candidate> best;
    for (int n = 2; n <= max_order; ++n) {
      auto poles = sk_poles(nu, h, pk, n);
      if (!poles) continue;
      // A lightly damped pole above the fitted frequencies is a resonance the data do not show
      // (it follows the approach of an irregular frequency); such a fit is not used.
      if (std::any_of(poles->begin(), poles->end(),
                      [&](const cd& p) { return p.imag() > nu.back() && -p.real() < 0.1 * std::abs(p); }))
        continue;
      Candidate c;
      bool ok = true;
      for (size_t e = 0; e < entries.size() && ok; ++e) {
        Modal m{*poles, {}};
        ok = fit_residues(nu, h[e], m);
        c.modal.push_back(std::move(m));
      }
      if (!ok) continue;
      // Passivity of the group's block: λ(ω), the least eigenvalue of its Hermitian part over
      // the grid. A shortfall is made up on the diagonal by a damping that vanishes at zero
      // frequency, D s/(s + ω_c) (Re = D ω²/(ω² + ω_c²) ≥ 0), with the corner ω_c that disturbs
      // the fit least.
      const int nd = static_cast<int>(dofs.size());
      std::vector<double> lambda(check.size());
      for (size_t x = 0; x < check.size(); ++x) {
        Eigen::MatrixXcd blk = Eigen::MatrixXcd::Zero(nd, nd);
        for (size_t e = 0; e < entries.size(); ++e) {
          const int r = static_cast<int>(std::find(dofs.begin(), dofs.end(), entries[e].first) - dofs.begin());
          const int q = static_cast<int>(std::find(dofs.begin(), dofs.end(), entries[e].second) - dofs.begin());
          blk(r, q) = evaluate(c.modal[e], cd(0.0, check[x]));
        }
        const Eigen::MatrixXcd herm = 0.5 * (blk + blk.adjoint());
        lambda[x] = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(herm).eigenvalues()(0);
      }
      // The fit at the data's frequencies, the same for every corner tried below.
      std::vector<std::vector<cd>> fitted(entries.size(), std::vector<cd>(w.size()));
      for (size_t e = 0; e < entries.size(); ++e)
        for (size_t k = 0; k < w.size(); ++k) fitted[e][k] = evaluate(c.modal[e], cd(0.0, nu[k]));
      c.worst = std::numeric_limits<double>::infinity();
      for (double corner : log_grid(nu.front() / 10.0, nu.back(), 24)) {
        double shift = 0.0;
        for (size_t x = 0; x < check.size(); ++x)
          if (lambda[x] < 0.0) shift = std::max(shift, -lambda[x] * (1.0 + corner * corner / (check[x] * check[x])));
        std::vector<double> error;
        double worst = 0.0;
        for (size_t e = 0; e < entries.size(); ++e) {
          const bool diag = entries[e].first == entries[e].second;
          double err = 0.0;
          for (size_t k = 0; k < w.size(); ++k) {
            const cd sk(0.0, nu[k]);
            const cd comp = diag ? shift * sk / (sk + corner) : cd{};
            err = std::max(err, std::abs(fitted[e][k] + comp - h[e][k]));
          }
          error.push_back(err / pk[e]);
          worst = std::max(worst, error.back());
        }
        if (worst < c.worst) {
          c.worst = worst;
          c.error = std::move(error);
          c.shift = shift;
          c.corner = corner;
        }
        if (shift == 0.0) break;  // passive as fitted
      }
      const bool better = !best || c.worst < best->worst;
      if (better) best = std::move(c);
      if (best->worst <= tolerance) break;
    }
    if (!best)
      throw BemError(data.source + ": no stable state-space fit of " + pair_name(entries[0].first, entries[0].second) +
                     " up to order " + std::to_string(max_order) + "; use radiation = convolution");
    for (size_t e = 0; e < entries.size(); ++e) {
      const auto [i, j] = entries[e];
      StateSpacePair sp = realise(best->modal[e], w_peak, i, j);
      if (i == j && best->shift > 0.0) {
        // D s/(s + ω_c) = D − D ω_c/(s + ω_c): one more state; a margin of 5 % for the
        // frequencies between the grid's.
        const double D = 1.05 * best->shift, wc = best->corner * w_peak;
        const Eigen::Index n = sp.A.rows();
        sp.A.conservativeResize(n + 1, n + 1);
        sp.A.row(n).setZero();
        sp.A.col(n).setZero();
        sp.A(n, n) = -wc;
        sp.B.conservativeResize(n + 1);
        sp.B(n) = 1.0;
        sp.C.conservativeResize(n + 1);
        sp.C(n) = -D * wc;
        sp.D = D;
      }
      out.report.push_back({i, j, static_cast<int>(sp.A.rows()), best->error[e], sp.D / pk[e]});
      out.pairs.push_back(std::move(sp));
    }
  }
  out.passivity = passivity(out.pairs, w.front() / 100.0, 10.0 * w.back());
  out.max_frequency = w.back();
  for (const PairFit& r : out.report) out.error = std::max(out.error, r.error);
  return out;
}

}  // namespace

RadiationFit fit_radiation(const BemData& data, int body, double tolerance, int max_order) {
  const BemBody& b = data.bodies.at(static_cast<size_t>(body));
  // The band ends below the first frequency where a diagonal pair's data are no longer those
  // of a radiating body: a negative damping, or an added mass that, having fallen below A∞
  // past the damping's peak, rises above it again (K̂ must approach K(0)/(iω), whose imaginary
  // part is negative). Both mark the approach of an irregular frequency of the BEM solution,
  // which a fit would follow with a spurious resonance.
  Vec6 b_peak = Vec6::Zero(), w_bpeak = Vec6::Zero();
  for (size_t k = 0; k < data.omega.size(); ++k)
    for (int d = 0; d < 6; ++d)
      if (std::abs(data.omega[k] * b.damping[k](d, d)) > b_peak(d)) {
        b_peak(d) = std::abs(data.omega[k] * b.damping[k](d, d));
        w_bpeak(d) = data.omega[k];
      }
  std::array<bool, 6> below{};
  double w_floor = 0.0;  // three times the highest frequency of a damping peak
  for (int d = 0; d < 6; ++d)
    if (b_peak(d) > 1e-6 * b_peak.maxCoeff()) w_floor = std::max(w_floor, 3.0 * w_bpeak(d));
  const auto irregular = [&](size_t k) {
    for (int d = 0; d < 6; ++d) {
      if (!(b_peak(d) > 1e-6 * b_peak.maxCoeff())) continue;
      if (b.damping[k](d, d) < -1e-3 * b_peak(d) / data.omega[k]) return true;
      if (data.omega[k] <= w_bpeak(d)) continue;
      const double a = b.added_mass[k](d, d) - b.added_mass_inf(d, d);
      if (a < 0.0) below[static_cast<size_t>(d)] = true;
      else if (below[static_cast<size_t>(d)]) return true;
    }
    return false;
  };
  std::vector<double> w;
  std::vector<Mat66c> H;
  for (size_t k = 0; k < data.omega.size(); ++k) {
    if (!(data.omega[k] > 0.0) || !std::isfinite(data.omega[k])) continue;  // zero and infinite frequency
    if (irregular(k)) break;
    w.push_back(data.omega[k]);
    H.push_back(radiation_response(b, data.omega[k], k));
  }
  // Its influence reaches below that frequency: the band is narrowed by tenths until every pair
  // fits within the tolerance, down to three times the highest damping peak's frequency.
  std::optional<RadiationFit> best;
  for (double top = w.empty() ? 0.0 : w.back();; top *= 0.9) {
    size_t n = 0;
    while (n < w.size() && w[n] <= top * (1.0 + 1e-12)) ++n;
    if (n < 8)
      throw BemError(data.source + ": too few frequencies (" + std::to_string(n) +
                     ") to fit a state-space radiation model");
    RadiationFit f = fit_band(data, {w.begin(), w.begin() + static_cast<long>(n)},
                              {H.begin(), H.begin() + static_cast<long>(n)}, tolerance, max_order);
    if (!best || f.error < best->error) best = std::move(f);
    if (best->error <= tolerance || top * 0.9 < w_floor) break;
  }
  return *best;
}

}  // namespace scn::marine
