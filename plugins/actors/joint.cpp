// Actor kind `joint`: drives a revolute or prismatic joint at a rate, or to a target position.
// mode = motion (default): the coordinate is prescribed (World::prescribe, a MotionProfile with
// optional `accel` ramps) and the effort is computed by hybrid dynamics; the drive stops at the
// joint's limits, and an effort above the joint's max_torque / max_force stops it and fails
// the action. mode = servo: a PID force element (joint_pid.hpp) follows the reference.
#include <cmath>
#include <limits>
#include <sstream>

#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "joint_pid.hpp"
#include "kinds.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;


class JointBehaviour final : public ActorBehaviour {
 public:
  JointBehaviour(JointPid& pid, JointPid::Gains gains, double rate, std::optional<double> target, double tol,
                 bool release)
      : pid_(pid), gains_(gains), rate_(rate), target_(target), tol_(tol), release_(release) {}

 private:
  void do_begin(ActorContext& c) override {
    mbd::World& w = c.world();
    const int mb = pid_.multibody(), j = pid_.joint();
    if (w.is_prescribed(mb, j)) w.release(mb, j);  // a motion drive hands over
    // Effective inertia of the coordinate at the current configuration.
    mbd::MatX M(w.nv(), w.nv());
    w.mass_matrix(w.q(), M);
    const int k = w.v_offset(mb) + w.model(mb).idx_v(j);
    JointPid::Gains g = gains_;
    g.inertia = M(k, k);
    if (!(g.inertia > 0.0) || !std::isfinite(g.inertia))
      throw SettingError("joint actor: the joint's effective inertia is not positive");
    const double t = c.time();
    // Continue from a held reference (no jump, integral kept); otherwise from where it is.
    const double start = pid_.enabled() ? pid_.reference(t) : w.joint_position(mb, j);
    if (!pid_.enabled()) {
      pid_.reset_integral();
      // The torque that holds the coordinate still here: M q̈ + F = 0 with q̈ = v = 0.
      mbd::VecX F(w.nv());
      w.generalized_forces(t, w.q(), mbd::VecX::Zero(w.nv()), F);
      pid_.set_hold(F(k));
    }
    double rate = rate_;
    if (target_) rate = *target_ >= start ? std::abs(rate_) : -std::abs(rate_);
    pid_.set_gains(g);
    pid_.drive(start, rate, t, target_);
    pid_.set_enabled(true);
    c.discontinuity();
  }
  void do_act(ActorContext& c, double dt) override {
    const double t = c.time();
    pid_.add_integral((pid_.reference(t) - c.world().joint_position(pid_.multibody(), pid_.joint())) * dt);
  }
  bool do_check(ActorContext& c) override {
    if (!target_) return false;
    const double t = c.time();
    return pid_.reference_reached(t) &&
           std::abs(c.world().joint_position(pid_.multibody(), pid_.joint()) - *target_) <= tol_;
  }
  void do_end(ActorContext& c, bool /*interrupted*/) override {
    if (release_) {
      pid_.set_enabled(false);
    } else {
      pid_.hold_at(pid_.reference(c.time()), c.time());
    }
    c.discontinuity();
  }
  JointPid& pid_;
  JointPid::Gains gains_;
  double rate_;
  std::optional<double> target_;
  double tol_;
  bool release_;
};

std::string format_coordinate(double x, bool revolute) {
  std::ostringstream os;
  os << (revolute ? x * 180.0 / M_PI : x) << (revolute ? " deg" : " m");
  return os.str();
}

// Motion mode: the coordinate follows a MotionProfile; the effort comes from the dynamics.
class MotionBehaviour final : public ActorBehaviour {
 public:
  MotionBehaviour(JointPid& pid, double rate, double accel, std::optional<double> target, bool release)
      : pid_(pid), rate_(rate), accel_(accel), target_(target), release_(release) {}

 private:
  void do_begin(ActorContext& c) override {
    mbd::World& w = c.world();
    const int mb = pid_.multibody(), j = pid_.joint();
    const mbd::Model& m = w.model(mb);
    const double t = c.time();
    pid_.set_enabled(false);  // a servo that held the joint hands over
    double q0 = w.joint_position(mb, j), v0 = w.joint_velocity(mb, j);
    if (const mbd::MotionProfile* p = w.profile(mb, j)) {
      q0 = p->position(t);
      v0 = p->rate(t);
    }
    const double lo = m.lower_limit(j), hi = m.upper_limit(j);
    double rate = rate_;
    std::optional<double> stop = target_;
    limit_stop_ = false;
    if (target_) rate = *target_ >= q0 ? std::abs(rate_) : -std::abs(rate_);
    // The limit in the direction of motion stops the drive when it comes before the target.
    // At rate 0 the drive holds the joint (a brake) and no limit is in its way.
    const double limit = rate > 0.0 ? hi : rate < 0.0 ? lo : std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(limit) && (!stop || (rate >= 0.0 ? *stop > limit : *stop < limit))) {
      stop = limit;
      limit_stop_ = true;
    }
    if (stop && (rate >= 0.0 ? q0 >= *stop : q0 <= *stop)) stop = q0;  // already there (or beyond)
    t_begin_ = t;
    w.prescribe(mb, j, mbd::MotionProfile::move(t, q0, v0, rate, accel_, stop));
    reports_.clear();
    failed_ = false;
    c.discontinuity();
  }
  void do_act(ActorContext&, double) override {}
  bool do_check(ActorContext& c) override {
    mbd::World& w = c.world();
    const int mb = pid_.multibody(), j = pid_.joint();
    const mbd::Model& m = w.model(mb);
    const double t = c.time();
    if (failed_) return true;
    const double effort = w.joint_effort(mb, j);
    const double cap = m.max_effort(j);
    if (std::isfinite(cap)) {
      DriveReport* r = report(m.joint_type(j) == mbd::JointType::prismatic ? "max_force" : "max_torque");
      if (r == nullptr && std::abs(effort) > cap) {
        reports_.push_back(DriveReport{m.joint_type(j) == mbd::JointType::prismatic ? "max_force" : "max_torque", t,
                                       effort, cap, std::abs(effort), t, true});
        // The drive's overload protection: stop (ramped when accel is given) and hold.
        w.prescribe(mb, j, w.profile(mb, j)->stopped(t, accel_));
        failed_ = true;
        c.discontinuity();
        return true;
      }
    }
    const mbd::MotionProfile* p = w.profile(mb, j);
    if ((target_ || limit_stop_) && t >= p->rest_time()) {
      if (limit_stop_ && report("limit") == nullptr) {
        reports_.push_back(DriveReport{"limit", p->rest_time(), *p->rest_position(), *p->rest_position(),
                                       std::abs(*p->rest_position()), p->rest_time(), false});
      }
      return true;
    }
    return false;
  }
  void do_end(ActorContext& c, bool /*interrupted*/) override {
    mbd::World& w = c.world();
    const int mb = pid_.multibody(), j = pid_.joint();
    const double t = c.time();
    if (release_) {
      w.release(mb, j);
    } else if (const mbd::MotionProfile* p = w.profile(mb, j)) {
      w.prescribe(mb, j, p->stopped(t, accel_));
    }
    c.discontinuity();
  }
  std::optional<double> do_time_of(std::string_view name, double value) const override {
    if (name != "angle" && name != "position") return std::nullopt;
    const mbd::MotionProfile* p = world_profile();
    if (p == nullptr) return std::nullopt;
    return p->time_of(value, t_begin_);
  }
  std::optional<double> do_end_time() const override {
    const mbd::MotionProfile* p = world_profile();
    if (p == nullptr || !(target_ || limit_stop_ || failed_)) return std::nullopt;
    const double t = p->rest_time();
    if (!std::isfinite(t)) return std::nullopt;
    return t;
  }
  std::vector<DriveReport> do_reports() const override { return reports_; }
  DriveReport* report(std::string_view what) {
    for (DriveReport& r : reports_)
      if (r.what == what) return &r;
    return nullptr;
  }
  const mbd::MotionProfile* world_profile() const { return world_ ? world_->profile(pid_.multibody(), pid_.joint()) : nullptr; }

 public:
  void bind(const mbd::World& w) { world_ = &w; }

 private:
  JointPid& pid_;
  const mbd::World* world_ = nullptr;
  double rate_, accel_;
  std::optional<double> target_;
  bool release_;
  bool limit_stop_ = false, failed_ = false;
  double t_begin_ = 0.0;
  std::vector<DriveReport> reports_;
};

class JointKind final : public ActorKind {
 public:
  const ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<ActorBehaviour> create(mbd::World& w, const Target& target, const Settings& s) const override {
    check_actor_settings("joint actor", m_, s);
    if (target.kind != TargetKind::joint || target.multibody < 0 || target.joint < 0)
      throw SettingError("joint actor needs a joint target, got '" + target.name + "'");
    const mbd::Model& model = w.model(target.multibody);
    const auto type = model.joint_type(target.joint);
    if (type != mbd::JointType::revolute && type != mbd::JointType::prismatic)
      throw SettingError("joint actor drives revolute and prismatic joints; '" + target.name + "' is neither");
    const bool revolute = type == mbd::JointType::revolute;
    const double max_rate = model.max_rate(target.joint);
    if (std::abs(driven_rate(m_, s)) > max_rate)  // m_.rate_capacity: the joint's max_rate
      throw SettingError("joint actor: rate " + format_coordinate(std::abs(s.number("rate")), revolute) +
                         "/s exceeds joint '" + target.name + "''s max_rate " + format_coordinate(max_rate, revolute) +
                         "/s: lower the rate or raise the capacity");
    JointPid* pid = nullptr;
    const std::string name = "joint_pid:" + target.name;
    for (int k = 0; k < w.num_forces() && !pid; ++k)
      if (w.force(k).name() == name) pid = dynamic_cast<JointPid*>(&w.force(k));
    if (!pid) pid = &w.add_force(std::make_unique<JointPid>(name, target.multibody, target.joint));
    JointPid::Gains g;
    g.kp = number_or_default(m_.settings, s, "kp");
    g.ki = number_or_default(m_.settings, s, "ki");
    g.kd = number_or_default(m_.settings, s, "kd");
    g.bandwidth = number_or_default(m_.settings, s, "bandwidth");
    std::optional<double> tgt;
    if (s.has("target")) tgt = s.number("target");
    const bool release = s.has("at_end") && s.get("at_end").text == "release";
    const bool servo = s.has("mode") && s.get("mode").text == "servo";
    if (!servo) {
      const double accel = s.has("accel") ? s.number("accel") : std::numeric_limits<double>::infinity();
      auto b = std::make_unique<MotionBehaviour>(*pid, s.number("rate"), accel, tgt, release);
      b->bind(w);
      return b;
    }
    return std::make_unique<JointBehaviour>(*pid, g, s.number("rate"), tgt,
                                            number_or_default(m_.settings, s, "tolerance"), release);
  }

 private:
  ActorManifest m_ = joint_actor_manifest();
};

}  // namespace

std::unique_ptr<plugin::ActorKind> make_joint_kind() { return std::make_unique<JointKind>(); }

}  // namespace scn::plugins
