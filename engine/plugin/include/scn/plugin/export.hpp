#pragma once
// The one registration entry point of a plug-in library.
//
//   #include <scn/plugin/export.hpp>
//   SCN_PLUGIN_REGISTER(registrar) {          // at global scope, once per library
//     registrar.add_actor(std::make_unique<MyKind>());
//   }
//
// Built as a shared library (the default) this exports, as Boost.DLL aliases in the
// "boostdll" section, `scn_plugin_register` (void(scn::plugin::Registrar&)),
// `scn_plugin_abi_version` (int(), returning the kAbiVersion of the headers it was built
// against) and `scn_plugin_abi_tag` (const char*(), the compile options that change the ABI,
// see abi_tag.hpp). Everything else can stay hidden (-fvisibility=hidden).
//
// Built with SCN_PLUGIN_STATIC and SCN_PLUGIN_NAME=<name> defined (scn_add_plugin does this
// for the static variant), it defines the ordinary function `scn_plugin_register_<name>`
// instead, so several plug-ins link into one executable without dlopen:
//
//   SCN_PLUGIN_DECLARE_STATIC(scn_actors);
//   registry.add_static("scn_actors", SCN_PLUGIN_STATIC_ENTRY(scn_actors));
#include "scn/plugin/registrar.hpp"
#include "scn/plugin/abi_tag.hpp"

#define SCN_PLUGIN_CAT_IMPL_(a, b) a##b
#define SCN_PLUGIN_CAT_(a, b) SCN_PLUGIN_CAT_IMPL_(a, b)

#define SCN_PLUGIN_DECLARE_STATIC(name) void scn_plugin_register_##name(::scn::plugin::Registrar&)
#define SCN_PLUGIN_STATIC_ENTRY(name) (&scn_plugin_register_##name)

#if defined(SCN_PLUGIN_STATIC)
#if !defined(SCN_PLUGIN_NAME)
#error "a static scn plug-in needs SCN_PLUGIN_NAME=<identifier> (scn_add_plugin sets it)"
#endif
#define SCN_PLUGIN_REGISTER(registrar)                                                   \
  SCN_PLUGIN_DECLARE_STATIC_NAMED_(SCN_PLUGIN_NAME);                                     \
  void SCN_PLUGIN_CAT_(scn_plugin_register_, SCN_PLUGIN_NAME)(::scn::plugin::Registrar & registrar)
#define SCN_PLUGIN_DECLARE_STATIC_NAMED_(name) \
  void SCN_PLUGIN_CAT_(scn_plugin_register_, name)(::scn::plugin::Registrar&)
#else
#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS
#endif
#include <boost/dll/alias.hpp>
#define SCN_PLUGIN_REGISTER(registrar)                                                   \
  static void scn_plugin_register_impl_(::scn::plugin::Registrar&);                      \
  static int scn_plugin_abi_version_impl_() { return ::scn::plugin::kAbiVersion; }      \
  static const char* scn_plugin_abi_tag_impl_() { return SCN_PLUGIN_ABI_TAG; }           \
  BOOST_DLL_ALIAS(scn_plugin_register_impl_, scn_plugin_register)                        \
  BOOST_DLL_ALIAS(scn_plugin_abi_version_impl_, scn_plugin_abi_version)                  \
  BOOST_DLL_ALIAS(scn_plugin_abi_tag_impl_, scn_plugin_abi_tag)                          \
  static void scn_plugin_register_impl_(::scn::plugin::Registrar & registrar)
#endif
