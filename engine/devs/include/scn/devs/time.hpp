#pragma once
// Simulation time of the discrete-event kernel: seconds as double, +inf for "passive".

#include <cmath>
#include <limits>

namespace scn::devs {

using Time = double;

inline constexpr Time kInfinity = std::numeric_limits<Time>::infinity();

[[nodiscard]] inline bool is_passive(Time t) noexcept { return t == kInfinity; }

}  // namespace scn::devs
