// The SDK's sampler conformance suite (sdk/include/refinery/sdk/conformance/sampler.h) on
// samplers written in Python: the examples' RingGrasp (continuous and discrete) and
// LearnedRing, made through core's PluginLoader exactly as a run makes them.
#include <memory>

#include <pybind11/embed.h>

#include "python_sampler.h"
#include "refinery/plugin_loader.h"
#include "refinery/sdk/conformance/sampler.h"

namespace py = pybind11;

namespace {

/// The interpreter, with the package and the examples importable; never finalized
/// (gtest's own exit must not race the interpreter's teardown).
void ensurePython() {
  static py::scoped_interpreter* interpreter = [] {
    auto* made = new py::scoped_interpreter();
    py::module_ sys = py::module_::import("sys");
    sys.attr("path").attr("insert")(0, REFINERY_PYTHON_BUILD_DIR);
    sys.attr("path").attr("insert")(0, REFINERY_SOURCE_DIR "/examples/python");
    py::module_::import("ring_sampler").attr("register")();
    return made;
  }();
  (void)interpreter;
}

refinery::testing::SamplerFactoryFn made(const std::string& plugin, int approaches = 0) {
  return [plugin, approaches]() -> std::shared_ptr<refinery::ParameterSampler> {
    ensurePython();
    refinery::PluginLoader loader;
    refinery::python::addRegisteredSamplers(loader, refinery::python::registeredSamplers());
    YAML::Node settings;
    settings["plugin"] = plugin;
    if (approaches > 0) settings["approaches"] = approaches;
    refinery::PluginContext context;
    context.key_path = "plugins.samplers.grasp_pose";
    return std::shared_ptr<refinery::ParameterSampler>(
        loader.create<refinery::ParameterSampler>(plugin, settings, context));
  };
}

// The ring samples grasp positions (3 values), so only grasp contexts.
std::vector<refinery::SampleContext> grasps() {
  return {refinery::testing::cubeContext("grasp_pose", "can1", 3, 0.15),
          refinery::testing::cubeContext("grasp_pose_left", "can2", 3, 0.15)};
}

using refinery::testing::LearnableSamplerConformance;
using refinery::testing::SamplerConformance;
using refinery::testing::SamplerFactoryParam;

INSTANTIATE_TEST_SUITE_P(
    PythonSamplers, SamplerConformance,
    ::testing::Values(SamplerFactoryParam{"ring", made("ring"), grasps(), 50},
                      SamplerFactoryParam{"ring_discrete", made("ring", 8), grasps(), 50},
                      SamplerFactoryParam{"learned_ring", made("learned_ring"), grasps(), 50}),
    SamplerFactoryParam::name);

INSTANTIATE_TEST_SUITE_P(PythonSamplers, LearnableSamplerConformance,
                         ::testing::Values(SamplerFactoryParam{"learned_ring", made("learned_ring"),
                                                               grasps(), 50}),
                         SamplerFactoryParam::name);

}  // namespace
