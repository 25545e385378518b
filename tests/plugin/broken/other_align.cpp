// A plug-in built with another Eigen alignment (as -march or EIGEN_MAX_STATIC_ALIGN_BYTES
// would give): same headers and ABI version, different layout of fixed-size vectors.
#include <scn/plugin/export.hpp>

#include "dummy_kind.hpp"

SCN_PLUGIN_REGISTER(registrar) { registrar.add_actor(std::make_unique<scn::test::DummyKind>("aligned_tug")); }
