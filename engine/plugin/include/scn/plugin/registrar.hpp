#pragma once
// What a plug-in library's registration entry point receives: it adds its actor kinds and
// force modules here. The host implements it; a plug-in needs only this header and api.hpp.
#include <memory>

#include "scn/plugin/api.hpp"

namespace scn::plugin {

/// Filled by a plug-in's `SCN_PLUGIN_REGISTER(registrar) { ... }` body. Kinds are handed
/// over; the host keeps the library loaded while any of them, or anything they create, lives.
/// Not copyable; valid only during the registration call.
class Registrar {
 public:
  Registrar() = default;
  Registrar(const Registrar&) = delete;
  Registrar& operator=(const Registrar&) = delete;
  virtual ~Registrar() = default;

  void add_actor(std::unique_ptr<ActorKind> kind) { do_add_actor(std::move(kind)); }
  void add_force(std::unique_ptr<ForceModuleKind> kind) { do_add_force(std::move(kind)); }

 private:
  virtual void do_add_actor(std::unique_ptr<ActorKind> kind) = 0;
  virtual void do_add_force(std::unique_ptr<ForceModuleKind> kind) = 0;
};

/// Signature of the registration entry point.
using RegisterFunction = void(Registrar&);
/// Signature of the ABI version entry point.
using AbiVersionFunction = int();

/// Names of the exported entry points (Boost.DLL aliases in the "boostdll" section).
inline constexpr const char* kRegisterSymbol = "scn_plugin_register";
inline constexpr const char* kAbiSymbol = "scn_plugin_abi_version";

}  // namespace scn::plugin
