#pragma once
// The host's registry of actor kinds and force modules, filled from plug-in libraries
// (Boost.DLL) or from statically linked plug-ins, and the factory the runtime creates
// actor behaviours and force elements through.
//
// Lifetime: every library is held by a shared handle. Kinds, and every object created
// through create_actor / create_force, hold that handle, so a library is unloaded only when
// the registry and all of its objects are gone — whatever order they are destroyed in.
// Force elements a kind adds to the World itself (from ActorKind::create) are covered by a
// keep-alive element the registry appends to the World after them.
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scn/plugin/api.hpp"
#include "scn/plugin/registrar.hpp"

namespace scn::plugin {

/// A plug-in could not be found, loaded or registered. The message says what to do.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A plug-in threw while creating an object. Names the plug-in (its file) and the kind; the
/// caller stops the run cleanly and keeps its results so far.
class CreateError final : public PluginError {
 public:
  CreateError(std::string plugin, std::string kind, std::string message, bool setting_error);
  const std::string& plugin() const { return plugin_; }
  const std::string& kind() const { return kind_; }
  /// The plug-in rejected a setting (SettingError) rather than failing otherwise.
  bool setting_error() const { return setting_error_; }

 private:
  std::string plugin_, kind_;
  bool setting_error_;
};

/// A loaded library (opaque); shared by everything created from it.
class Library;

/// One registered kind as listed by `scn plugins`.
struct ActorKindInfo {
  const ActorManifest* manifest = nullptr;
  std::string origin;  // library file, or "static:<name>"
};
struct ForceModuleInfo {
  const ForceModuleManifest* manifest = nullptr;
  std::string origin;
};

class Registry final {
 public:
  Registry();
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;
  Registry(Registry&&) noexcept;
  Registry& operator=(Registry&&) noexcept;

  // ---- filling ----
  /// Loads a plug-in library and registers its kinds, all or none. Throws PluginError when
  /// the file does not exist, is not a shared library, lacks the entry points (naming the one
  /// missing and SCN_PLUGIN_REGISTER), was built for another ABI (both numbers), registers a
  /// kind that is already registered (both origins), or throws while registering.
  void load(const std::filesystem::path& file);
  /// Registers a statically linked plug-in (SCN_PLUGIN_STATIC_ENTRY(name)); same checks.
  void add_static(const std::string& name, RegisterFunction* entry);
  /// Registers one kind provided by the host itself.
  void add_actor(std::unique_ptr<ActorKind> kind, const std::string& origin);
  void add_force(std::unique_ptr<ForceModuleKind> kind, const std::string& origin);

  // ---- look-up ----
  [[nodiscard]] const ActorKind* actor(std::string_view name) const;
  [[nodiscard]] const ForceModuleKind* force(std::string_view name) const;
  /// Library file (or "static:<name>") a kind came from; empty if unknown.
  [[nodiscard]] std::string actor_origin(std::string_view name) const;
  [[nodiscard]] std::string force_origin(std::string_view name) const;
  /// In name order.
  [[nodiscard]] std::vector<ActorKindInfo> actors() const;
  [[nodiscard]] std::vector<ForceModuleInfo> forces() const;
  /// Library files loaded, in load order.
  [[nodiscard]] std::vector<std::filesystem::path> libraries() const;
  [[nodiscard]] bool empty() const;
  /// Folders searched (set by load_plugins), named in "unknown kind" messages.
  void set_searched(std::vector<std::filesystem::path> dirs);
  [[nodiscard]] const std::vector<std::filesystem::path>& searched() const;

  // ---- creating (the runtime's entry) ----
  /// A behaviour for one action of actor kind `kind`. The result keeps the library loaded.
  /// Throws PluginError for an unknown kind (listing the search path), CreateError when the
  /// plug-in throws.
  [[nodiscard]] std::unique_ptr<ActorBehaviour> create_actor(std::string_view kind, mbd::World& world,
                                                             const Target& target, const Settings& settings) const;
  /// A force element of module `kind`, to hand to World::add_force. The result keeps the
  /// library loaded; unwrap() reaches the plug-in's own element. Errors as create_actor.
  [[nodiscard]] std::unique_ptr<mbd::ForceElement> create_force(std::string_view kind, const mbd::World& world,
                                                                const std::string& instance, const Target& target,
                                                                const Settings& settings,
                                                                const Environment& environment) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The plug-in's element inside a force element made by Registry::create_force (the element
/// itself for any other).
mbd::ForceElement& unwrap(mbd::ForceElement& element);
const mbd::ForceElement& unwrap(const mbd::ForceElement& element);

/// An observable of a force element that implements ObservableSource (after unwrap); nullopt
/// when it does not report that name.
std::optional<double> observable(const mbd::ForceElement& element, std::string_view name);
/// The same for an actor behaviour that implements ObservableSource (through the host's wrapper).
std::optional<double> observable(const ActorBehaviour& behaviour, std::string_view name);

}  // namespace scn::plugin
