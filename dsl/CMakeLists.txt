# scn_dsl: the .scn language front end (grammar, resolver, checks, dry-run plan).
# The X3 grammar is confined to src/parser.cpp.
scn_add_library(scn_dsl
  SOURCES
    src/parser.cpp
    src/diagnostics.cpp
    src/units.cpp
    src/manifests.cpp
    src/ir.cpp
    src/resolve.cpp
    src/checks.cpp
    src/plan.cpp
  DEPS scn::manifest_api scn::env_spec
  PRIVATE_DEPS scn_shipped_manifests Boost::headers nlohmann_json::nlohmann_json fmt::fmt)
# The source tree's stdlib serves only programs inside this build tree; an installed scn reads
# <prefix>/share/scn/stdlib.
target_compile_definitions(scn_dsl PRIVATE SCN_DEFAULT_STDLIB_DIR="${PROJECT_SOURCE_DIR}/stdlib"
                                           SCN_BUILD_TREE_DIR="${PROJECT_BINARY_DIR}")
