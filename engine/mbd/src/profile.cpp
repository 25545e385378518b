#include <scn/mbd/profile.hpp>

#include <algorithm>

namespace scn::mbd {

namespace {
bool instant(double accel) { return !(accel > 0.0) || std::isinf(accel); }
}  // namespace

MotionProfile MotionProfile::hold(double t0, double q) {
  MotionProfile p;
  p.seg_[0] = Segment{t0, q, 0.0, 0.0};
  p.n_ = 1;
  return p;
}

MotionProfile MotionProfile::move(double t0, double q0, double v0, double rate, double accel,
                                  std::optional<double> stop_at) {
  const double A = std::abs(accel);
  MotionProfile p;
  p.n_ = 0;
  if (!stop_at) {
    if (instant(A) || v0 == rate) {
      p.push(t0, q0, rate, 0.0);
      return p;
    }
    const double dv = rate - v0;
    const double ta = std::abs(dv) / A;
    const double a = dv > 0 ? A : -A;
    p.push(t0, q0, v0, a);
    p.push(t0 + ta, q0 + ta * (v0 + 0.5 * a * ta), rate, 0.0);
    return p;
  }
  const double S = *stop_at;
  if (rate == 0.0 || q0 == S) return hold(t0, q0 == S ? S : q0);
  // Work along the direction of motion: x = dir·(q − q0), w = dir·q̇.
  const double dir = rate > 0 ? 1.0 : -1.0;
  const double d = dir * (S - q0);
  const double r = std::abs(rate);
  double t = t0, x = 0.0, w = dir * v0;
  auto add = [&](double dt, double acc) {  // a segment of length dt at acceleration dir·acc
    p.push(t, q0 + dir * x, dir * w, dir * acc);
    x += dt * (w + 0.5 * acc * dt);
    w += acc * dt;
    t += dt;
  };
  if (d <= 0.0) return hold(t0, q0);  // the stop lies behind: stay (the caller chose the sign)
  if (instant(A)) {
    w = r;
    add(d / r, 0.0);
    p.push(t, S, 0.0, 0.0);
    return p;
  }
  if (w < 0.0) add(-w / A, A);  // moving away: come to rest first
  const double remaining = d - x;
  if (remaining <= 0.0) {
    p.push(t, S, 0.0, 0.0);
    return p;
  }
  const double s0 = w * w / (2.0 * A);
  if (s0 >= remaining) {  // cannot stop in time at |accel|: the deceleration that lands on S
    const double a = w * w / (2.0 * remaining);
    add(w / a, -a);
  } else if (w > r) {  // slow to the rate, cruise, stop
    const double d1 = (w * w - r * r) / (2.0 * A), d2 = r * r / (2.0 * A);
    add((w - r) / A, -A);
    add((remaining - d1 - d2) / r, 0.0);
    add(r / A, -A);
  } else {
    const double d1 = (r * r - w * w) / (2.0 * A), d2 = r * r / (2.0 * A);
    if (d1 + d2 <= remaining) {
      if (r > w) add((r - w) / A, A);
      add((remaining - d1 - d2) / r, 0.0);
      add(r / A, -A);
    } else {  // triangular: the peak rate the distance allows
      const double vp = std::sqrt((2.0 * A * remaining + w * w) / 2.0);
      add((vp - w) / A, A);
      add(vp / A, -A);
    }
  }
  p.push(t, S, 0.0, 0.0);
  return p;
}

MotionProfile MotionProfile::stopped(double t, double accel) const {
  const double q = position(t), v = rate(t);
  const double A = std::abs(accel);
  if (v == 0.0 || instant(A)) return hold(t, q);
  MotionProfile p;
  p.n_ = 0;
  const double a = v > 0 ? -A : A;
  const double ts = std::abs(v) / A;
  p.push(t, q, v, a);
  p.push(t + ts, q + 0.5 * v * ts, 0.0, 0.0);
  return p;
}

std::optional<double> MotionProfile::time_of(double value, double t_from) const {
  for (int k = 0; k < n_; ++k) {
    const Segment& s = seg_[k];
    const double hi = k + 1 < n_ ? seg_[k + 1].t : kInfinity;
    const double lo = std::max(s.t, t_from);
    if (lo > hi) continue;
    const double c = s.q - value;
    // Roots τ of ½a·τ² + v·τ + c = 0, smallest first, kept when t_k + τ lies in [lo, hi].
    double roots[2];
    int nr = 0;
    if (s.a == 0.0) {
      if (s.v != 0.0) roots[nr++] = -c / s.v;
      else if (c == 0.0) roots[nr++] = lo - s.t;
    } else {
      const double disc = s.v * s.v - 2.0 * s.a * c;
      if (disc < 0.0) continue;
      const double sq = std::sqrt(disc);
      // Stable pair: τ1 = −(v + sign(v)·√disc)/a, τ2 = 2c / (−(v + sign(v)·√disc)).
      const double qv = -(s.v + (s.v >= 0 ? sq : -sq));
      roots[nr++] = qv / s.a;
      if (qv != 0.0) roots[nr++] = 2.0 * c / qv;
      if (nr == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
    }
    const double slack = 1e-12 * (1.0 + std::abs(lo));
    for (int i = 0; i < nr; ++i) {
      const double tc = s.t + roots[i];
      if (tc >= lo - slack && tc <= hi + slack) return std::max(tc, lo);
    }
  }
  return std::nullopt;
}

}  // namespace scn::mbd
