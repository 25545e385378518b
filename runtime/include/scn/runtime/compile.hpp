#pragma once
// dsl::Document ──compile──▶ RunSpec: the one place the runtime reads the language's types.
// Afterwards nothing of `dsl::` is used (tests/runtime checks the sources for it).
#include <stdexcept>

#include "scn/dsl/diagnostics.hpp"
#include "scn/dsl/ir.hpp"
#include "scn/dsl/manifests.hpp"
#include "scn/runtime/run_spec.hpp"

namespace scn::runtime {

/// Compiles a checked document. `sources` (may be null) gives positions for messages;
/// `manifests` says who provides each observable a condition names (the registry lint used).
RunSpec compile(const dsl::Document& doc, const dsl::SourceSet* sources, const dsl::ManifestRegistry& manifests);

}  // namespace scn::runtime
