#pragma once
#include <stdexcept>

#include <scn/plugin/api.hpp>

namespace scn::test {

class Idle final : public plugin::ActorBehaviour {
  void do_act(plugin::ActorContext&, double) override {}
};

// An actor kind with a given name; create() throws when asked to.
class DummyKind final : public plugin::ActorKind {
 public:
  explicit DummyKind(std::string name, bool throws = false) : throws_(throws) { m_.name = std::move(name); }
  const plugin::ActorManifest& manifest() const override { return m_; }
  std::unique_ptr<plugin::ActorBehaviour> create(mbd::World&, const plugin::Target&,
                                                 const plugin::Settings&) const override {
    if (throws_) throw std::runtime_error("boom: the winch drum is missing");
    return std::make_unique<Idle>();
  }

 private:
  plugin::ActorManifest m_;
  bool throws_;
};

class ThrowingModule final : public plugin::ForceModuleKind {
 public:
  ThrowingModule() { m_.name = "thrower_force"; }
  const plugin::ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World&, const std::string&, const plugin::Target&,
                                            const plugin::Settings&, const plugin::Environment&) const override {
    throw plugin::SettingError("setting 'stiffness' must be positive");
  }

 private:
  plugin::ForceModuleManifest m_;
};

}  // namespace scn::test
