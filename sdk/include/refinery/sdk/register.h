#pragma once
/// @file
/// Registration macros for plugin authors. In one source file of a plugin library:
///
///     class MySamplerFactory : public refinery::SamplerFactory { ... create(...) ... };
///     REFINERY_REGISTER_SAMPLER(MySamplerFactory, "my_sampler")
///
/// The factory type must be an unqualified class name, default-constructible. A library
/// may register several plugins (of any interfaces). Build it with refinery_add_plugin()
/// (CMake), which adds the ABI version symbol and hidden visibility.

#include <type_traits>

#include <boost/dll/alias.hpp>

#include "refinery/collision_world.h"
#include "refinery/domain.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plugin.h"
#include "refinery/task_planner.h"

#define REFINERY_DETAIL_REGISTER(Interface, FactoryType, NameString)                         \
  namespace refinery_plugin_detail_##FactoryType {                                           \
    static_assert(std::is_base_of_v<::refinery::PluginFactory<Interface>, FactoryType>,      \
                  #FactoryType " must derive from refinery::PluginFactory<" #Interface ">"); \
    const ::refinery::PluginEntry& entry() {                                                 \
      static const FactoryType factory{};                                                    \
      static const ::refinery::PluginEntry registration{                                     \
          ::refinery::PluginInterfaceOf<Interface>::value, NameString, &factory};            \
      return registration;                                                                   \
    }                                                                                        \
  }                                                                                          \
  BOOST_DLL_ALIAS_SECTIONED(refinery_plugin_detail_##FactoryType::entry,                     \
                            refinery_plugin_##FactoryType, refinery)

/// Registers a TaskPlannerFactory under `NameString` (the config's `plugin:` value).
#define REFINERY_REGISTER_TASK_PLANNER(FactoryType, NameString) \
  REFINERY_DETAIL_REGISTER(::refinery::TaskPlanner, FactoryType, NameString)
/// Registers a MotionPlannerFactory.
#define REFINERY_REGISTER_MOTION_PLANNER(FactoryType, NameString) \
  REFINERY_DETAIL_REGISTER(::refinery::MotionPlanner, FactoryType, NameString)
/// Registers a CollisionWorldFactory.
#define REFINERY_REGISTER_COLLISION_WORLD(FactoryType, NameString) \
  REFINERY_DETAIL_REGISTER(::refinery::CollisionWorld, FactoryType, NameString)
/// Registers a SamplerFactory (ParameterSampler or LearnableSampler).
#define REFINERY_REGISTER_SAMPLER(FactoryType, NameString) \
  REFINERY_DETAIL_REGISTER(::refinery::ParameterSampler, FactoryType, NameString)
/// Registers a DomainFactory (an interface layer: PDDL, problems, bound plans).
#define REFINERY_REGISTER_DOMAIN(FactoryType, NameString) \
  REFINERY_DETAIL_REGISTER(::refinery::Domain, FactoryType, NameString)
