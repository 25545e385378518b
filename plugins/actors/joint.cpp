// Actor kind `joint`: drives a revolute or prismatic joint at a rate, or to a target
// position, through a PID force element (joint_pid.hpp).
#include <cmath>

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

class JointKind final : public ActorKind {
 public:
  const ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<ActorBehaviour> create(mbd::World& w, const Target& target, const Settings& s) const override {
    check_settings("joint actor", m_.settings, s);
    if (target.kind != TargetKind::joint || target.multibody < 0 || target.joint < 0)
      throw SettingError("joint actor needs a joint target, got '" + target.name + "'");
    const mbd::Model& model = w.model(target.multibody);
    const auto type = model.joint_type(target.joint);
    if (type != mbd::JointType::revolute && type != mbd::JointType::prismatic)
      throw SettingError("joint actor drives revolute and prismatic joints; '" + target.name + "' is neither");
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
    return std::make_unique<JointBehaviour>(*pid, g, s.number("rate"), tgt,
                                            number_or_default(m_.settings, s, "tolerance"), release);
  }

 private:
  ActorManifest m_ = joint_actor_manifest();
};

}  // namespace

std::unique_ptr<plugin::ActorKind> make_joint_kind() { return std::make_unique<JointKind>(); }

}  // namespace scn::plugins
