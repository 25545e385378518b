#pragma once
// DEVStone synthetic models (Glinsky and Wainer 2005; shapes as in the DEVStone comparisons
// of Risco-Martín et al. and the models of Cadmium 2 and xDEVS): LI, HI, HO and HOmod of
// width w and depth d, with no artificial work in the transitions. A generator fires once at
// t = 0 into every input of the top coupled model.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "scn/devs/coupled.hpp"

namespace scn::devs::devstone {

enum class Shape : std::uint8_t { kLI, kHI, kHO, kHOmod };

/// "LI", "HI", "HO" or "HOmod"; throws std::invalid_argument listing these otherwise.
Shape parse_shape(std::string_view name);
std::string_view shape_name(Shape s);

/// The root model: the DEVStone coupled model plus the generator ("generator").
std::unique_ptr<Coupled> make(Shape shape, int width, int depth);

/// Closed-form counts of Risco-Martín et al., for checking a run.
struct Expected {
  std::uint64_t atomics;
  std::uint64_t internal_transitions;
  std::uint64_t external_transitions;
  std::uint64_t events;
};
Expected expected(Shape shape, int width, int depth);

}  // namespace scn::devs::devstone
