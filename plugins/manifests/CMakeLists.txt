# Manifests of the shipped plug-ins (no dependency on the multibody kernel: the language
# links this library too).
scn_add_library(scn_shipped_manifests SOURCES shipped_manifests.cpp DEPS scn::manifest_api)
set_target_properties(scn_shipped_manifests PROPERTIES POSITION_INDEPENDENT_CODE ON)
