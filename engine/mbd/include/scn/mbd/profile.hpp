#pragma once
// Motion profile of a prescribed coordinate (a joint angle or position, a winch's unstretched
// length): piecewise constant acceleration, so position, rate and acceleration are known in
// closed form at every time and an integrator that follows q̈ meets them exactly.
//
//   segment k on [t_k, t_{k+1}):  q(t) = q_k + v_k·τ + ½·a_k·τ²,  q̇ = v_k + a_k·τ,  q̈ = a_k,
//   τ = t − t_k; the last segment runs on for ever (a hold, or a cruise at constant rate).
// Units are those of the coordinate: rad, rad/s, rad/s² or m, m/s, m/s².
// Fixed capacity, no allocation: a profile is copied into the World by value.
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace scn::mbd {

class MotionProfile final {
 public:
  struct Segment {
    double t = 0.0, q = 0.0, v = 0.0, a = 0.0;
  };
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// Holds q from t0 on.
  static MotionProfile hold(double t0, double q);

  /// From (q0, v0) at t0: change the rate to `rate` at |accel| (accel = ∞: at once), cruise,
  /// and when `stop_at` is given come to rest exactly there, decelerating at |accel| (at once
  /// when accel = ∞). The caller gives `rate` the sign that moves towards `stop_at`. When the
  /// distance is too short for the full rate the peak rate is lowered (triangular profile);
  /// when even stopping at once from v0 would overshoot, the deceleration is raised to
  /// v0²/(2·distance) so the stop is exact.
  static MotionProfile move(double t0, double q0, double v0, double rate, double accel,
                            std::optional<double> stop_at);

  /// From this profile's state at t: decelerate to rest at |accel| (∞: at once) and hold.
  MotionProfile stopped(double t, double accel) const;

  double position(double t) const {
    const Segment& s = at(t);
    const double tau = t - s.t;
    return s.q + tau * (s.v + 0.5 * s.a * tau);
  }
  double rate(double t) const {
    const Segment& s = at(t);
    return s.v + s.a * (t - s.t);
  }
  double acceleration(double t) const { return at(t).a; }

  /// Time at which the profile comes to rest for good (start of the final hold), or ∞ for a cruise.
  double rest_time() const {
    const Segment& s = seg_[n_ - 1];
    return (s.v == 0.0 && s.a == 0.0) ? s.t : kInfinity;
  }
  /// Final position when the profile comes to rest (nullopt for a cruise).
  std::optional<double> rest_position() const {
    if (rest_time() == kInfinity) return std::nullopt;
    return seg_[n_ - 1].q;
  }
  /// Earliest time ≥ t_from at which q(t) = value (exact, from the segments' quadratics), or
  /// nullopt if the profile never gets there.
  std::optional<double> time_of(double value, double t_from) const;

  int num_segments() const { return n_; }
  const Segment& segment(int k) const { return seg_[k]; }

 private:
  const Segment& at(double t) const {
    int k = n_ - 1;
    while (k > 0 && t < seg_[k].t) --k;
    return seg_[k];
  }
  void push(double t, double q, double v, double a) { seg_[n_++] = Segment{t, q, v, a}; }
  std::array<Segment, 5> seg_{};
  int n_ = 1;
};

}  // namespace scn::mbd
