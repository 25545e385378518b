// Actor kind `wire`: pays a wire in or out at a rate (L0 changes continuously), optionally
// to a target unstretched length, and can switch it between wire and spring behaviour.
// `rate` is the rate of L0, the unstretched length of one part: the hook speed. `line_rate`
// is the rope speed at the drum of a wire reeved with n parts: rate = line_rate / n.
#include <optional>

#include <scn/mbd/forces.hpp>
#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "kinds.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;


class WireBehaviour final : public ActorBehaviour {
 public:
  WireBehaviour(mbd::Wire& wire, double rate, std::optional<mbd::Wire::Type> type, std::optional<double> length)
      : wire_(wire), rate_(rate), type_(type), length_(length) {}

 private:
  void do_begin(ActorContext& c) override {
    if (type_) wire_.set_type(*type_);
    wire_.set_pay_rate(rate_, c.time());
    c.discontinuity();
  }
  void do_act(ActorContext&, double) override {}
  bool do_check(ActorContext& c) override { return reached(c.time()); }
  void do_end(ActorContext& c, bool interrupted) override {
    const double t = c.time();
    if (!interrupted && reached(t)) wire_.set_unstretched_length(*length_, t);
    wire_.set_pay_rate(0.0, t);
    c.discontinuity();
  }
  bool reached(double t) const {
    if (!length_) return false;
    const double L0 = wire_.unstretched_length(t);
    return rate_ < 0.0 ? L0 <= *length_ : L0 >= *length_;
  }
  mbd::Wire& wire_;
  double rate_;
  std::optional<mbd::Wire::Type> type_;
  std::optional<double> length_;
};

class WireKind final : public ActorKind {
 public:
  const ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<ActorBehaviour> create(mbd::World&, const Target& target, const Settings& s) const override {
    check_settings("wire actor", m_.settings, s);
    if (target.kind != TargetKind::wire || target.wire == nullptr)
      throw SettingError("wire actor needs a wire target, got '" + target.name + "'");
    std::optional<mbd::Wire::Type> type;
    if (s.has("type")) type = s.get("type").text == "spring" ? mbd::Wire::Type::spring : mbd::Wire::Type::wire;
    std::optional<double> length;
    if (s.has("length")) length = s.number("length");
    const bool by_hook = s.has("rate"), by_line = s.has("line_rate");
    if (by_hook == by_line)
      throw SettingError("wire actor on '" + target.name + "': give exactly one of 'rate' (hook speed) and " +
                         "'line_rate' (rope speed at the drum)");
    const double rate =
        by_hook ? s.number("rate") : s.number("line_rate") / static_cast<double>(target.wire->params().parts);
    return std::make_unique<WireBehaviour>(*target.wire, rate, type, length);
  }

 private:
  ActorManifest m_ = wire_actor_manifest();
};

}  // namespace

std::unique_ptr<plugin::ActorKind> make_wire_kind() { return std::make_unique<WireKind>(); }

}  // namespace scn::plugins
