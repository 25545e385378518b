#pragma once
// Registry of actor-kind and force-module manifests. `builtin_manifests()` holds the shipped
// plug-ins' manifests (the same declarations the plug-ins return); the plug-in host adds the
// ones its libraries provide.
#include <map>
#include <string>
#include <vector>

#include "scn/plugin/manifest.hpp"

namespace scn::dsl {

class ManifestRegistry {
 public:
  // Returns false when the name is already taken (a kind registered twice).
  bool add_actor(plugin::ActorManifest m);
  bool add_force(plugin::ForceModuleManifest m);
  const plugin::ActorManifest* actor(const std::string& name) const;
  const plugin::ForceModuleManifest* force(const std::string& name) const;
  std::vector<std::string> actor_names() const;
  std::vector<std::string> force_names() const;
  // Observables of a target kind: its intrinsic ones (scn/plugin/observables.hpp), then those
  // actor kinds and force modules on that kind declare.
  std::vector<plugin::ObservableSpec> observables(plugin::TargetKind target) const;

 private:
  std::map<std::string, plugin::ActorManifest> actors_;
  std::map<std::string, plugin::ForceModuleManifest> forces_;
};

// The shipped kinds: joint, wire, body, normal actors; gravity, damper, contact, spring_damper.
ManifestRegistry builtin_manifests();

}  // namespace scn::dsl
