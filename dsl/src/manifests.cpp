// The registry of manifests the language checks against.
#include "scn/dsl/manifests.hpp"

#include "scn/plugin/observables.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::dsl {

using namespace plugin;
namespace d = plugin::dim;

bool ManifestRegistry::add_actor(ActorManifest m) {
  const std::string key = m.name;
  return actors_.emplace(key, std::move(m)).second;
}
bool ManifestRegistry::add_force(ForceModuleManifest m) {
  const std::string key = m.name;
  return forces_.emplace(key, std::move(m)).second;
}
const ActorManifest* ManifestRegistry::actor(const std::string& name) const {
  const auto it = actors_.find(name);
  return it == actors_.end() ? nullptr : &it->second;
}
const ForceModuleManifest* ManifestRegistry::force(const std::string& name) const {
  const auto it = forces_.find(name);
  return it == forces_.end() ? nullptr : &it->second;
}
std::vector<std::string> ManifestRegistry::actor_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : actors_) out.push_back(k);
  return out;
}
std::vector<std::string> ManifestRegistry::force_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : forces_) out.push_back(k);
  return out;
}
std::vector<ObservableSpec> ManifestRegistry::observables(TargetKind target) const {
  // The target's own observables first, then what actor kinds and force modules add.
  std::vector<ObservableSpec> out;
  auto add = [&](const ObservableSpec& o) {
    for (const auto& e : out)
      if (e.name == o.name) return;
    out.push_back(o);
  };
  for (const IntrinsicObservable& o : intrinsic_observables())
    if (o.target == target) add(o.spec);
  for (const auto& [k, m] : actors_)
    if (m.target == target)
      for (const auto& o : m.observables) add(o);
  for (const auto& [k, m] : forces_)
    if (m.target == target)
      for (const auto& o : m.observables) add(o);
  return out;
}

ManifestRegistry builtin_manifests() {
  // The shipped plug-ins' own manifests (plugins/manifests), so lint without loaded
  // plug-ins reads the same declarations as a run with them.
  ManifestRegistry r;
  for (ActorManifest& m : plugins::shipped_actor_manifests()) r.add_actor(std::move(m));
  for (ForceModuleManifest& m : plugins::shipped_force_manifests()) r.add_force(std::move(m));
  return r;
}

}  // namespace scn::dsl
