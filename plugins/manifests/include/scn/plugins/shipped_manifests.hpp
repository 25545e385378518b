#pragma once
// The manifests of the shipped actor kinds and force modules, in a library with no
// dependency beyond the manifest types: the plug-ins return these, and the language reads
// the same ones when no plug-in is loaded, so each setting and observable is declared once.
#include <vector>

#include "scn/plugin/manifest.hpp"

namespace scn::plugins {

plugin::ActorManifest joint_actor_manifest();
plugin::ActorManifest wire_actor_manifest();
plugin::ActorManifest body_actor_manifest();
plugin::ActorManifest normal_actor_manifest();

plugin::ForceModuleManifest gravity_module_manifest();
plugin::ForceModuleManifest damper_module_manifest();
plugin::ForceModuleManifest contact_module_manifest();
plugin::ForceModuleManifest spring_damper_module_manifest();
plugin::ForceModuleManifest support_module_manifest();

std::vector<plugin::ActorManifest> shipped_actor_manifests();
std::vector<plugin::ForceModuleManifest> shipped_force_manifests();

}  // namespace scn::plugins
