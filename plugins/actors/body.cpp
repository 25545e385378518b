// Actor kind `body`: for the action's window, applies a given force and torque at a body's
// centre of mass, and/or switches a named force-module instance on (off again at the end).
#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "kinds.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;


/// F at the centre of mass and a couple n, world axes.
class BodyLoad final : public mbd::ForceElement {
 public:
  BodyLoad(std::string name, mbd::BodyRef b, const mbd::Vec3& com, const mbd::Vec3& F, const mbd::Vec3& n)
      : ForceElement(std::move(name)), b_(b), com_(com), F_(F), n_(n) {
    set_enabled(false);
  }

 private:
  void do_apply(const mbd::World&, double, mbd::ForceAccumulator& acc) override {
    acc.add_force_at_body_point(b_, F_, com_);
    acc.add_world_torque(b_, n_);
  }
  mbd::BodyRef b_;
  mbd::Vec3 com_, F_, n_;
};

class BodyBehaviour final : public ActorBehaviour {
 public:
  BodyBehaviour(mbd::ForceElement* load, mbd::ForceElement* module) : load_(load), module_(module) {}

 private:
  void do_begin(ActorContext& c) override { set(c, true); }
  void do_act(ActorContext&, double) override {}
  void do_end(ActorContext& c, bool) override { set(c, false); }
  void set(ActorContext& c, bool on) {
    if (load_) load_->set_enabled(on);
    if (module_) module_->set_enabled(on);
    c.discontinuity();
  }
  mbd::ForceElement* load_;
  mbd::ForceElement* module_;
};

class BodyKind final : public ActorKind {
 public:
  const ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<ActorBehaviour> create(mbd::World& w, const Target& target, const Settings& s) const override {
    check_settings("body actor", m_.settings, s);
    const mbd::BodyRef b = require_body(target, "body actor");
    mbd::ForceElement* module = nullptr;
    if (s.has("module")) {
      const std::string& name = s.get("module").text;
      try {
        module = &w.force(name);
      } catch (const std::exception&) {
        throw SettingError("body actor: no force module named '" + name + "' in the model");
      }
    }
    mbd::ForceElement* load = nullptr;
    if (s.has("force") || s.has("torque")) {
      const mbd::Vec3 F = s.has("force") ? to_vec(s.get("force").vector) : mbd::Vec3::Zero();
      const mbd::Vec3 n = s.has("torque") ? to_vec(s.get("torque").vector) : mbd::Vec3::Zero();
      const std::string name = "body_load:" + target.name + "#" + std::to_string(w.num_forces());
      load = &w.add_force(std::make_unique<BodyLoad>(name, b, com_user(w, b), F, n));
    }
    if (!module && !load) throw SettingError("body actor needs 'force', 'torque' or 'module'");
    return std::make_unique<BodyBehaviour>(load, module);
  }

 private:
  ActorManifest m_ = body_actor_manifest();
};

}  // namespace

std::unique_ptr<plugin::ActorKind> make_body_kind() { return std::make_unique<BodyKind>(); }

}  // namespace scn::plugins
