// Force module `gravity`: uniform gravity on every body (mbd::Gravity), F_i = m_i·g.
#include <scn/mbd/forces.hpp>
#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "modules.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;

class GravityModule final : public ForceModuleKind {
 public:
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World&, const std::string& instance, const Target&,
                                            const Settings& s,
                                            const Environment& env) const override {
    check_settings("gravity", m_.settings, s);
    const mbd::Vec3 g = s.has("g") ? to_vec(s.get("g").vector) : mbd::Vec3(0.0, 0.0, -env.gravity);
    return std::make_unique<mbd::Gravity>(g, instance);
  }

 private:
  ForceModuleManifest m_ = gravity_module_manifest();
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_gravity_module() { return std::make_unique<GravityModule>(); }

}  // namespace scn::plugins
