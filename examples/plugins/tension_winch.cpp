// Actor kind `tension_winch`: a constant-tension winch. While the action runs it pays the
// wire out when its tension is above the set value and hauls in when below:
//   rate = clamp(gain·(T − T_set), −max_rate, +max_rate)      (m/s, rate of L0)
// updated at every Act() (Ku and Ha 2016, 4.3.2); the wire stops (rate 0) when it ends.
#include <algorithm>

#include <scn/mbd/forces.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

namespace {

using namespace scn::plugin;
namespace d = scn::plugin::dim;

ActorManifest winch_manifest() {
  ActorManifest m;
  m.name = "tension_winch";
  m.target = TargetKind::wire;
  m.description = "holds a wire's tension by paying out or hauling in";
  m.settings = {
      quantity("tension", d::force).required().min(0.0).describe("tension to hold (all parts)"),
      quantity("max_rate", d::velocity).default_value(0.05).min(0.0).describe("fastest pay-in/out"),
      quantity("gain", d::velocity / d::force).default_value(1e-6).min(0.0)
          .describe("pay-out rate per newton of excess tension"),
  };
  return m;
}

class WinchBehaviour final : public ActorBehaviour {
 public:
  WinchBehaviour(scn::mbd::Wire& wire, double tension, double max_rate, double gain)
      : wire_(wire), tension_(tension), max_rate_(max_rate), gain_(gain) {}

 private:
  void do_begin(ActorContext& c) override { update(c); }
  void do_act(ActorContext& c, double) override { update(c); }
  void do_end(ActorContext& c, bool) override {
    wire_.set_pay_rate(0.0, c.time());
    c.discontinuity();
  }
  void update(ActorContext& c) {
    const double rate = std::clamp(gain_ * (wire_.total_tension() - tension_), -max_rate_, max_rate_);
    if (rate != wire_.pay_rate()) {
      wire_.set_pay_rate(rate, c.time());
      c.discontinuity();
    }
  }
  scn::mbd::Wire& wire_;
  double tension_, max_rate_, gain_;
};

class WinchKind final : public ActorKind {
 public:
  const ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<ActorBehaviour> create(scn::mbd::World&, const Target& target,
                                         const Settings& s) const override {
    check_settings("tension_winch", m_.settings, s);
    if (target.kind != TargetKind::wire || target.wire == nullptr)
      throw SettingError("tension_winch needs a wire target, got '" + target.name + "'");
    return std::make_unique<WinchBehaviour>(*target.wire, s.number("tension"),
                                            number_or_default(m_.settings, s, "max_rate"),
                                            number_or_default(m_.settings, s, "gain"));
  }

 private:
  ActorManifest m_ = winch_manifest();
};

}  // namespace

SCN_PLUGIN_REGISTER(registrar) { registrar.add_actor(std::make_unique<WinchKind>()); }
