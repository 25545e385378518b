#pragma once
// The shipped force modules.
#include <memory>

#include <scn/plugin/api.hpp>

namespace scn::plugins {

std::unique_ptr<plugin::ForceModuleKind> make_gravity_module();
std::unique_ptr<plugin::ForceModuleKind> make_damper_module();
std::unique_ptr<plugin::ForceModuleKind> make_contact_module();
std::unique_ptr<plugin::ForceModuleKind> make_spring_damper_module();
std::unique_ptr<plugin::ForceModuleKind> make_support_module();

}  // namespace scn::plugins
