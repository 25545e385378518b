#pragma once
// The compile options that change the layout of the types scn and its plug-ins share without
// changing a header: Eigen's alignment of fixed-size vectors and matrices, which -march sets
// (16 bytes with SSE, 32 with AVX, 64 with AVX-512) unless EIGEN_MAX_*ALIGN_BYTES or
// EIGEN_DONT_ALIGN override it. SCN_PLUGIN_ABI_TAG expands in each library that includes this
// header after Eigen; scn refuses a plug-in whose tag differs from its own, naming both.
#include <Eigen/Core>

#define SCN_PLUGIN_ABI_STR_IMPL_(x) #x
#define SCN_PLUGIN_ABI_STR_(x) SCN_PLUGIN_ABI_STR_IMPL_(x)
#define SCN_PLUGIN_ABI_TAG                                                                  \
  "Eigen static alignment " SCN_PLUGIN_ABI_STR_(EIGEN_MAX_STATIC_ALIGN_BYTES) " bytes, "    \
  "dynamic alignment " SCN_PLUGIN_ABI_STR_(EIGEN_MAX_ALIGN_BYTES) " bytes"

namespace scn::plugin {

using AbiTagFunction = const char*();
inline constexpr const char* kAbiTagSymbol = "scn_plugin_abi_tag";

}  // namespace scn::plugin
