#pragma once
/// @file
/// PluginLoader: finds plugin libraries, checks their ABI version, and creates plugin
/// objects from their factories. Every object it creates holds its shared library loaded
/// through its deleter, so an object may outlive the loader.
///
/// Search order (first match of a plugin name wins): the paths given in Options (a run
/// config's `plugin_paths`), REFINERY_PLUGIN_PATH (colon-separated), the folder beside
/// the core library (<libdir>/refinery/plugins, which is build/lib/refinery/plugins in a
/// build tree and <prefix>/lib/refinery/plugins when installed, wherever it was moved),
/// the folder beside the executable (../lib/refinery/plugins), and the install prefix
/// configured at build time. Factories added in-process with addFactory() (an application
/// that defines plugins in its own code, e.g. a Python sampler) come before all of these.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/plugin.h"
#include "refinery/plugin_context.h"

namespace refinery {

/// Deletes a plugin object, then lets go of the library that holds its code.
class PluginDeleter {
 public:
  PluginDeleter() = default;
  explicit PluginDeleter(std::shared_ptr<const void> library) : library_(std::move(library)) {}
  /// Deletes the object, then drops this deleter's hold on the library (unique_ptr::reset()
  /// keeps its deleter, so holding on would keep the library loaded after the object).
  template <class T>
  void operator()(T* object) const {
    delete object;  // NOLINT: the object's destructor lives in the library kept alive here
    library_.reset();
  }
  const std::shared_ptr<const void>& library() const { return library_; }

 private:
  mutable std::shared_ptr<const void> library_;
};

template <class T>
using PluginPtr = std::unique_ptr<T, PluginDeleter>;

/// Wraps an object made by plugin code (e.g. a CollisionWorld::clone()) so that it keeps
/// the same library loaded as `owner` does.
template <class T, class U>
PluginPtr<T> adoptPluginObject(const PluginPtr<U>& owner, std::unique_ptr<T> object) {
  return PluginPtr<T>(object.release(), owner.get_deleter());
}

/// One plugin found in a library.
struct PluginInfo {
  std::string name;
  PluginInterface interface = PluginInterface::Sampler;
  std::filesystem::path library;
  std::uint32_t abi_version = 0;
  std::string description;
};

/// What happened to one file the loader looked at (for `refinery plugins --verbose`).
struct LoadAttempt {
  std::filesystem::path path;
  bool accepted = false;
  std::string outcome;  ///< "2 plugins", "not a Refinery plugin", "ABI 3, expected 1", dlerror text
};

class PluginLoader {
 public:
  struct Options {
    std::vector<std::filesystem::path> paths;  ///< searched first, in order
    bool use_environment = true;               ///< REFINERY_PLUGIN_PATH
    bool use_default_paths = true;  ///< beside the core library / executable, install prefix
  };

  PluginLoader();
  explicit PluginLoader(Options options);
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  /// The folders searched, in order (existing or not).
  const std::vector<std::filesystem::path>& searchPath() const { return search_path_; }
  /// Every plugin found, in search order; a name found again later is shadowed and not listed.
  std::vector<PluginInfo> list();
  /// Every library file looked at, and why it was accepted or refused.
  std::vector<LoadAttempt> attempts();

  /// Creates plugin `plugin_name` of interface I with its YAML settings. Throws PluginError
  /// when it is not found (listing every path and library tried) and rethrows errors from
  /// the plugin's factory as core errors (ConfigError stays ConfigError).
  template <class I>
  PluginPtr<I> create(const std::string& plugin_name, const YAML::Node& config,
                      const PluginContext& context) {
    Created made = createErased(
        PluginInterfaceOf<I>::value, plugin_name, config, context,
        [](const PluginFactoryBase& factory, const std::string& name, const YAML::Node& settings,
           const PluginContext& ctx) {
          return static_cast<void*>(
              static_cast<const PluginFactory<I>&>(factory).create(name, settings, ctx).release());
        });
    return PluginPtr<I>(static_cast<I*>(made.object), PluginDeleter(std::move(made.library)));
  }

  /// Whether a plugin of that interface and name can be found.
  bool has(PluginInterface interface, const std::string& plugin_name);

  /// Registers a factory that lives in this process rather than in a plugin library (the
  /// Python module's samplers). It is found before any library's plugin of the same
  /// interface and name, and replaces an earlier in-process one. `origin` stands where
  /// `refinery plugins` shows a library (e.g. "python:my_module.MyRing"). Objects it
  /// creates hold `factory` alive through their deleter, as a library's hold their library.
  void addFactory(PluginInterface interface, const std::string& plugin_name,
                  std::shared_ptr<const PluginFactoryBase> factory, const std::string& origin,
                  const std::string& description = "");

 private:
  struct Created {
    void* object;
    std::shared_ptr<const void> library;
  };
  using Maker = void* (*)(const PluginFactoryBase&, const std::string&, const YAML::Node&,
                          const PluginContext&);
  Created createErased(PluginInterface interface, const std::string& plugin_name,
                       const YAML::Node& config, const PluginContext& context, Maker make);
  void scan();

  struct Found;
  std::vector<std::filesystem::path> search_path_;
  std::vector<Found> found_;
  std::vector<LoadAttempt> attempts_;
  bool scanned_ = false;
};

}  // namespace refinery
