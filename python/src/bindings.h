#pragma once
// The parts of the extension refinery._refinery, one function per file, and what they
// share: the config handle that refinery.load_config returns.

#include <filesystem>

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include "refinery/run_config.h"

namespace refinery::python {

/// A run config as refinery.load_config read it. The file and the overrides are kept so
/// that run() and train() read them again exactly as the CLI's `run` and `train` do (a
/// `weights:` file must exist for a run, not for training).
struct LoadedConfig {
  std::filesystem::path file;
  YAML::Node overrides;
  RunConfig config;  ///< read with weights_must_exist = false

  RunConfig forRun() const { return RunConfig::load(file, true, overrides); }
  RunConfig forTraining() const { return RunConfig::load(file, false, overrides); }
};

/// Python's json.loads of `text`: how the JSON the CLI writes becomes the same Python data.
pybind11::object jsonToPython(const std::string& text);

void bindErrors(pybind11::module_& module);  // module.cpp
void bindRun(pybind11::module_& module);     // bind_run.cpp: run, train, bench
void bindRobot(pybind11::module_& module);   // bind_robot.cpp: RobotModel
void bindMotion(pybind11::module_& module);  // bind_motion.cpp: _plan_motion

}  // namespace refinery::python
