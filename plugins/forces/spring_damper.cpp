// Force module `spring_damper` between two body points a and b:
//   l = |p_b − p_a|, u = (p_b − p_a)/l, l̇ = (v_b − v_a)·u
//   T = k·(l − L) + c·l̇            (N, positive in tension)
//   force T·u on a, −T·u on b;     V = ½·k·(l − L)²
#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "modules.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;

class SpringDamper final : public mbd::ForceElement {
 public:
  SpringDamper(std::string name, const PointRef& a, const PointRef& b, double k, double c, double L)
      : ForceElement(std::move(name)), a_(a.body), b_(b.body), pa_(to_vec(a.position)), pb_(to_vec(b.position)),
        k_(k), c_(c), L_(L) {}

 private:
  void do_apply(const mbd::World& w, double, mbd::ForceAccumulator& acc) override {
    const mbd::Vec3 r = w.point_position(b_, pb_) - w.point_position(a_, pa_);
    const double l = r.norm();
    if (l < 1e-12) return;  // direction undefined
    const mbd::Vec3 u = r / l;
    const double ldot = (w.point_velocity(b_, pb_) - w.point_velocity(a_, pa_)).dot(u);
    const double T = k_ * (l - L_) + c_ * ldot;
    acc.add_force_at_body_point(a_, T * u, pa_);
    acc.add_force_at_body_point(b_, -T * u, pb_);
  }
  double do_potential_energy(const mbd::World& w, double) const override {
    const double l = (w.point_position(b_, pb_) - w.point_position(a_, pa_)).norm();
    return 0.5 * k_ * (l - L_) * (l - L_);
  }
  mbd::BodyRef a_, b_;
  mbd::Vec3 pa_, pb_;
  double k_, c_, L_;
};

class SpringDamperModule final : public ForceModuleKind {
 public:
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World&, const std::string& instance, const Target&,
                                            const Settings& s,
                                            const Environment&) const override {
    check_settings("spring_damper '" + instance + "'", m_.settings, s);
    auto n = [&](const char* k) { return number_or_default(m_.settings, s, k); };
    return std::make_unique<SpringDamper>(instance, s.get("from").point, s.get("to").point, n("stiffness"),
                                          n("damping"), n("length"));
  }

 private:
  ForceModuleManifest m_ = spring_damper_module_manifest();
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_spring_damper_module() {
  return std::make_unique<SpringDamperModule>();
}

}  // namespace scn::plugins
