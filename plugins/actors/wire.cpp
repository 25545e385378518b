// Actor kind `wire`: a winch pays a wire in or out. The unstretched length L0 follows a motion
// profile: the rate changes at once, or ramped at `accel` at start and stop, and an action
// with `length` comes to rest exactly there. `rate` is the hook speed (the rate of L0 per
// part); `line_speed` the drum's (n parts: line_speed = n·rate). A lead-line pull above the
// wire's max_line_pull stops the winch and fails the action.
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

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
  WireBehaviour(mbd::Wire& wire, double rate, double accel, std::optional<mbd::Wire::Type> type,
                std::optional<double> length)
      : wire_(wire), rate_(rate), accel_(accel), type_(type), length_(length) {}

 private:
  void do_begin(ActorContext& c) override {
    const double t = c.time();
    if (type_) wire_.set_type(*type_);
    t_begin_ = t;
    reports_.clear();
    failed_ = false;
    const double L0 = wire_.unstretched_length(t), v0 = wire_.pay_rate(t);
    std::optional<double> stop = length_;
    // A target behind the direction of the rate is already reached: hold.
    if (stop && (rate_ < 0.0 ? L0 <= *stop : L0 >= *stop)) stop = L0;
    wire_.set_length_profile(mbd::MotionProfile::move(t, L0, v0, rate_, accel_, stop));
    c.discontinuity();
  }
  void do_act(ActorContext&, double) override {}
  bool do_check(ActorContext& c) override {
    const double t = c.time();
    if (failed_) return true;
    const double cap = wire_.params().max_line_pull;
    const double pull = wire_.line_pull();
    if (pull > cap) {
      reports_.push_back(DriveReport{"max_line_pull", t, pull, cap, pull, t, true});
      wire_.set_length_profile(wire_.length_profile().stopped(t, accel_));  // the winch stops
      failed_ = true;
      c.discontinuity();
      return true;
    }
    return length_ && t >= wire_.length_profile().rest_time();
  }
  void do_end(ActorContext& c, bool /*interrupted*/) override {
    wire_.set_length_profile(wire_.length_profile().stopped(c.time(), accel_));
    c.discontinuity();
  }
  std::optional<double> do_time_of(std::string_view name, double value) const override {
    if (name != "length") return std::nullopt;
    return wire_.length_profile().time_of(value, t_begin_);
  }
  std::optional<double> do_end_time() const override {
    if (!length_ && !failed_) return std::nullopt;
    const double t = wire_.length_profile().rest_time();
    if (!std::isfinite(t)) return std::nullopt;
    return t;
  }
  std::vector<DriveReport> do_reports() const override { return reports_; }
  mbd::Wire& wire_;
  double rate_, accel_;
  std::optional<mbd::Wire::Type> type_;
  std::optional<double> length_;
  double t_begin_ = 0.0;
  bool failed_ = false;
  std::vector<DriveReport> reports_;
};

class WireKind final : public ActorKind {
 public:
  const ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<ActorBehaviour> create(mbd::World&, const Target& target, const Settings& s) const override {
    check_actor_settings("wire actor", m_, s);
    if (target.kind != TargetKind::wire || target.wire == nullptr)
      throw SettingError("wire actor needs a wire target, got '" + target.name + "'");
    const mbd::Wire::Params& p = target.wire->params();
    const double rate = driven_rate(m_, s, p.parts);  // the hook speed, from rate or line_speed
    if (std::abs(rate) > p.max_rate) {               // m_.rate_capacity: the wire's max_rate
      std::ostringstream os;
      os << "wire actor: hook speed " << std::abs(rate) << " m/s exceeds wire '" << target.name << "''s max_rate "
         << p.max_rate << " m/s: lower the rate or raise the capacity";
      throw SettingError(os.str());
    }
    std::optional<mbd::Wire::Type> type;
    if (s.has("type")) type = s.get("type").text == "spring" ? mbd::Wire::Type::spring : mbd::Wire::Type::wire;
    std::optional<double> length;
    if (s.has("length")) length = s.number("length");
    const double accel = s.has("accel") ? s.number("accel") : std::numeric_limits<double>::infinity();
    return std::make_unique<WireBehaviour>(*target.wire, rate, accel, type, length);
  }

 private:
  ActorManifest m_ = wire_actor_manifest();
};

}  // namespace

std::unique_ptr<plugin::ActorKind> make_wire_kind() { return std::make_unique<WireKind>(); }

}  // namespace scn::plugins
