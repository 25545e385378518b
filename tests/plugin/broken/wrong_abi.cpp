// A plug-in built for another ABI version: the entry points are there, the number is not ours.
#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS
#endif
#include <boost/dll/alias.hpp>

#include <scn/plugin/registrar.hpp>

static void wrong_register(scn::plugin::Registrar&) {}
static int wrong_abi() { return scn::plugin::kAbiVersion + 41; }
BOOST_DLL_ALIAS(wrong_register, scn_plugin_register)
BOOST_DLL_ALIAS(wrong_abi, scn_plugin_abi_version)
