#pragma once
// The shipped actor kinds (paper Table 2: joint, wire and body actors, and the collector).
#include <memory>

#include <scn/plugin/api.hpp>

namespace scn::plugins {

std::unique_ptr<plugin::ActorKind> make_joint_kind();
std::unique_ptr<plugin::ActorKind> make_wire_kind();
std::unique_ptr<plugin::ActorKind> make_body_kind();
std::unique_ptr<plugin::ActorKind> make_normal_kind();

}  // namespace scn::plugins
