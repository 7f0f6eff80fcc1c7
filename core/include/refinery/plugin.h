#pragma once
/// @file
/// What a plugin library exports: factories, one per registered plugin. Plugin authors use
/// the REFINERY_REGISTER_* macros of refinery/sdk/register.h rather than this directly.

#include <cstdint>
#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "refinery/plugin_context.h"
#include "refinery/version.h"

namespace refinery {

class TaskPlanner;
class MotionPlanner;
class CollisionWorld;
class ParameterSampler;
class Domain;

enum class PluginInterface { TaskPlanner, MotionPlanner, CollisionWorld, Sampler, Domain };

/// "task_planner", "motion_planner", "collision_world", "sampler", "domain" (the config's
/// words).
const char* toString(PluginInterface interface);

class PluginFactoryBase {
 public:
  PluginFactoryBase() = default;
  PluginFactoryBase(const PluginFactoryBase&) = delete;
  PluginFactoryBase& operator=(const PluginFactoryBase&) = delete;
  virtual ~PluginFactoryBase();
  /// One line for `refinery plugins`.
  virtual std::string description() const { return {}; }
};

/// A factory of one interface. create() validates `config` (the plugin's YAML mapping as
/// written, `plugin:` key included, so that its marks still give line numbers): an unknown
/// key is a ConfigError listing the valid keys. refinery::ConfigReader (config.h) does
/// the bookkeeping.
template <class Interface>
class PluginFactory : public PluginFactoryBase {
 public:
  using InterfaceType = Interface;
  virtual std::unique_ptr<Interface> create(const std::string& name, const YAML::Node& config,
                                            const PluginContext& context) const = 0;
};

using TaskPlannerFactory = PluginFactory<TaskPlanner>;
using MotionPlannerFactory = PluginFactory<MotionPlanner>;
using CollisionWorldFactory = PluginFactory<CollisionWorld>;
using SamplerFactory = PluginFactory<ParameterSampler>;
using DomainFactory = PluginFactory<Domain>;

template <class Interface>
struct PluginInterfaceOf;
template <>
struct PluginInterfaceOf<TaskPlanner> {
  static constexpr PluginInterface value = PluginInterface::TaskPlanner;
};
template <>
struct PluginInterfaceOf<MotionPlanner> {
  static constexpr PluginInterface value = PluginInterface::MotionPlanner;
};
template <>
struct PluginInterfaceOf<CollisionWorld> {
  static constexpr PluginInterface value = PluginInterface::CollisionWorld;
};
template <>
struct PluginInterfaceOf<ParameterSampler> {
  static constexpr PluginInterface value = PluginInterface::Sampler;
};
template <>
struct PluginInterfaceOf<Domain> {
  static constexpr PluginInterface value = PluginInterface::Domain;
};

/// One registration, as exported by a plugin library.
struct PluginEntry {
  PluginInterface interface;
  const char* name;
  const PluginFactoryBase* factory;
};

/// The section of the shared library that holds the registrations (Boost.DLL aliases).
#define REFINERY_PLUGIN_SECTION refinery
/// The exported symbol (uint32) that carries the ABI version a library was built for.
#define REFINERY_PLUGIN_ABI_SYMBOL "refinery_plugin_abi_version"

}  // namespace refinery
