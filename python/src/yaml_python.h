#pragma once
// YAML nodes to Python objects and back: a config's overrides, a Python sampler's
// settings, and the weights a Python learnable sampler saves and loads.

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

namespace refinery::python {

/// dict -> mapping, list/tuple/numpy array -> sequence, None -> null, bool/int/float/str ->
/// scalar (a float keeps every digit). Throws ConfigError naming `where` for anything else.
YAML::Node toYaml(const pybind11::handle& value, const std::string& where);

/// mapping -> dict, sequence -> list, scalar -> int, float, bool or str (the first that
/// reads the whole scalar, as YAML 1.2's core schema would), null -> None.
pybind11::object fromYaml(const YAML::Node& node);

}  // namespace refinery::python
