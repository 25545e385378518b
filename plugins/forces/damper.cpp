// Force module `damper`: translational and rotational damping of a body, linear and quadratic:
//   F = −(c·v + c₂·|v|·v)   at the centre of mass, v its velocity (world axes)
//   n = −(c_r·ω + c_r2·|ω|·ω)                     ω the body's angular velocity
#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "modules.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;

class Damper final : public mbd::ForceElement {
 public:
  Damper(std::string name, mbd::BodyRef b, mbd::Vec3 com, double c, double c2, double cr, double cr2)
      : ForceElement(std::move(name)), b_(b), com_(com), c_(c), c2_(c2), cr_(cr), cr2_(cr2) {}

 private:
  void do_apply(const mbd::World& w, double, mbd::ForceAccumulator& acc) override {
    const mbd::Vec3 v = w.point_velocity(b_, com_);
    acc.add_force_at_body_point(b_, -(c_ + c2_ * v.norm()) * v, com_);
    if (cr_ > 0.0 || cr2_ > 0.0) {
      const mbd::Vec3 om = angular_velocity(w, b_);
      acc.add_world_torque(b_, -(cr_ + cr2_ * om.norm()) * om);
    }
  }
  mbd::BodyRef b_;
  mbd::Vec3 com_;
  double c_, c2_, cr_, cr2_;
};

class DamperModule final : public ForceModuleKind {
 public:
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World& w, const std::string& instance, const Target& t,
                                            const Settings& s,
                                            const Environment&) const override {
    check_settings("damper '" + instance + "'", m_.settings, s);
    const mbd::BodyRef b = require_body(t, "damper '" + instance + "'");
    auto n = [&](const char* k) { return number_or_default(m_.settings, s, k); };
    return std::make_unique<Damper>(instance, b, com_user(w, b), n("linear"), n("quadratic"), n("angular"),
                                    n("angular_quadratic"));
  }

 private:
  ForceModuleManifest m_ = damper_module_manifest();
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_damper_module() { return std::make_unique<DamperModule>(); }

}  // namespace scn::plugins
