#pragma once
// Whether a fixed explicit step can integrate the bodies resting on `support` modules.
//
// For each body a support module acts on, the motion of its own joint coordinates about the
// initial state is linearised: M δq̈ + K δq + C δv = 0 with K = ∂F/∂q (tangent increments) and
// C = ∂F/∂v by forward differences of the generalized forces F (M q̈ + F = 0), the other
// coordinates held. Each eigenvalue λ of [[0, I], [−M⁻¹K, −M⁻¹C]] must be integrable at the
// step h: for rk4 and euler the amplification |R(λh)| (R(z) = 1 + z + z²/2 + z³/6 + z⁴/24,
// resp. 1 + z) may not grow a mode by more than 5 % per second; for semi_implicit_euler
// |λ|h ≤ 2, for ab2/ab3/ab4 |λ|h ≤ 0.5, 0.5, 0.3 (inside their stability regions). Other
// integrators (implicit or adaptive) are not checked.
#include <string>

#include "plant.hpp"
#include "scn/runtime/run_spec.hpp"

namespace scn::runtime {

/// Throws CompileError at the first support module of a body whose supports the step
/// cannot integrate, naming the mode, the largest step that can, and what else to do.
void check_support_step(const RunSpec& spec, Plant& plant, const std::string& method, double step);

}  // namespace scn::runtime
