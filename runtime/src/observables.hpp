#pragma once
// Binds each observable of the run spec to a reader of the plant, through its declaration:
// intrinsic quantities (scn/plugin/observables.hpp), force-module outputs (ObservableSource of
// the module instances on the target), or the running behaviour of an actor kind.
#include <functional>
#include <string>

#include "plant.hpp"

namespace scn::runtime {

/// The behaviour of the latest action of `kind` on `target` (null when none has started).
using ActorSource = std::function<const plugin::ActorBehaviour*(const std::string& target, const std::string& kind)>;

/// A reader of an intrinsic quantity of a target.
std::function<double()> bind_intrinsic(plugin::Quantity q, const plugin::Target& t, const mbd::World& w);

/// A reader of the observable's current value (SI), valid after the World's last evaluation.
/// Throws CompileError when the target or module is not in the plant.
std::function<double()> bind_observable(const ObservableSpec& o, const Plant& plant, const ActorSource& actors);

}  // namespace scn::runtime
