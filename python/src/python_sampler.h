#pragma once
// Samplers written in Python behind core's ParameterSampler / LearnableSampler, and the
// factory that core's PluginLoader calls for them (PluginLoader::addFactory), so that a
// config names a Python sampler like any plugin. refinery.register_sampler(name, cls)
// keeps the class in refinery._registered_samplers; registeredSamplers() reads that.
//
// Every call into Python takes the GIL (the long calls of the module run without it).
// A Python exception raised in a sampler is carried to the module's top as PythonError
// (a PluginError, so that plugin code passes it on untouched) and raised again as itself;
// refinery.ConfigError raised by Python (e.g. in load()) becomes a C++ ConfigError.

#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "refinery/error.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plugin.h"
#include "refinery/plugin_loader.h"

namespace refinery::python {

/// A Python exception on its way through C++; restore() makes it Python's error again.
class PythonError : public PluginError {
 public:
  PythonError(const std::string& message, pybind11::error_already_set error);
  ~PythonError() override;
  /// Sets the Python error indicator to the original exception (needs the GIL).
  void restore() const;

 private:
  std::shared_ptr<pybind11::error_already_set> error_;
};

/// Throws `error` as the core error it stands for: refinery.ConfigError -> ConfigError
/// (and so on for the module's error kinds), anything else -> PythonError. `where` leads
/// the message (e.g. "sampler 'my_ring': sample()").
[[noreturn]] void rethrowPython(pybind11::error_already_set& error, const std::string& where);

/// The factory of one registered Python sampler class (or any callable that makes one).
class PythonSamplerFactory final : public SamplerFactory {
 public:
  PythonSamplerFactory(std::string name, pybind11::object factory);
  ~PythonSamplerFactory() override;
  std::string description() const override { return description_; }
  /// Reads `config` against the class's `settings` (a dict of defaults: the valid keys
  /// besides `plugin`), calls the class with those keyword arguments, and wraps the
  /// instance. An unknown key is a ConfigError naming its line and the valid keys.
  std::unique_ptr<ParameterSampler> create(const std::string& name, const YAML::Node& config,
                                           const PluginContext& context) const override;
  /// "python:module.Class"
  const std::string& origin() const { return origin_; }

 private:
  std::string name_;
  std::unique_ptr<pybind11::object> factory_;
  std::string origin_;
  std::string description_;
};

/// Makes the C++ sampler for one Python sampler instance (LearnableSampler when it is a
/// refinery.LearnableSampler). `label` names it in errors.
std::unique_ptr<ParameterSampler> wrapPythonSampler(pybind11::object instance,
                                                    const std::string& label);

/// The samplers registered with refinery.register_sampler, as factories (needs the GIL).
struct RegisteredSampler {
  std::string name;
  std::shared_ptr<const PythonSamplerFactory> factory;
};
std::vector<RegisteredSampler> registeredSamplers();

/// Adds them to `loader` (no GIL needed: the factories are made already).
void addRegisteredSamplers(PluginLoader& loader, const std::vector<RegisteredSampler>& samplers);

}  // namespace refinery::python
