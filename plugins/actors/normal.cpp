// Actor kind `normal`: the paper's collector. It does nothing; its action ends by its
// `until` condition or interval, and it joins or fans out triggers.
#include "kinds.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;

class NormalBehaviour final : public ActorBehaviour {
  void do_act(ActorContext&, double) override {}
};

class NormalKind final : public ActorKind {
 public:
  const ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<ActorBehaviour> create(mbd::World&, const Target&, const Settings&) const override {
    return std::make_unique<NormalBehaviour>();
  }

 private:
  ActorManifest m_ = normal_actor_manifest();
};

}  // namespace

std::unique_ptr<plugin::ActorKind> make_normal_kind() { return std::make_unique<NormalKind>(); }

}  // namespace scn::plugins
