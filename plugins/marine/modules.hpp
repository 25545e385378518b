#pragma once
// The marine force modules.
#include <memory>

#include <scn/plugin/api.hpp>

namespace scn::plugins {

std::unique_ptr<plugin::ForceModuleKind> make_hydrostatic_module();

}  // namespace scn::plugins
