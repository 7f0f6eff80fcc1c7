// refinery._refinery: the extension behind the Python package `refinery` (python/refinery/
// __init__.py makes the public API of it). This file: the module, the error kinds, config
// loading, the plugin list and PDDL planning; bind_run.cpp has run, train and bench,
// bind_robot.cpp the robot model, sample_context.cpp what samplers see.
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "bindings.h"
#include "error_text.h"
#include "interrupt.h"
#include "plan_output.h"
#include "plugins_output.h"
#include "python_sampler.h"
#include "refinery/deadline.h"
#include "refinery/default_config.h"
#include "refinery/error.h"
#include "refinery/parameter_sampler.h"
#include "refinery/pddl/task.h"
#include "refinery/plugin_loader.h"
#include "refinery/task_planner.h"
#include "refinery/version.h"
#include "sample_context.h"
#include "yaml_python.h"

namespace py = pybind11;

namespace refinery::python {

py::object jsonToPython(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

namespace {

// The Python classes of the error kinds. Held for the life of the process (the module is
// never unloaded), so no destructor runs after the interpreter is gone.
PyObject* error_class = nullptr;
PyObject* config_error_class = nullptr;
PyObject* plugin_error_class = nullptr;
PyObject* model_error_class = nullptr;
PyObject* pddl_error_class = nullptr;

PyObject* newErrorClass(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("refinery.") + name;
  PyObject* cls = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (cls == nullptr) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(cls));
  return cls;
}

void setError(PyObject* cls, const std::exception& e) {
  // The message the CLI prints after "refinery: error: ".
  PyErr_SetString(cls, app::oneLine(e.what()).c_str());
}

LoadedConfig loadConfig(const std::string& file, const py::object& overrides) {
  LoadedConfig loaded;
  loaded.file = file;
  if (!overrides.is_none()) loaded.overrides = toYaml(overrides, file + ": overrides");
  loaded.config = RunConfig::load(loaded.file, false, loaded.overrides);
  return loaded;
}

py::object plugins(const std::vector<std::string>& paths, bool verbose) {
  PluginLoader::Options options;
  for (const auto& path : paths) options.paths.emplace_back(path);
  PluginLoader loader(options);
  addRegisteredSamplers(loader, registeredSamplers());
  nlohmann::json json;
  {
    py::gil_scoped_release release;
    json = app::pluginsJson(loader, verbose);
  }
  return jsonToPython(json.dump());
}

/// What `refinery plan --json` prints.
py::object planPddl(const std::string& domain, const std::string& problem,
                    const std::optional<std::string>& planner_name, double time_limit) {
  const std::string planner = planner_name.value_or(defaultPlugin("task_planner"));
  nlohmann::json j;
  {
    SigintGuard guard;
    py::gil_scoped_release release;
    const pddl::Task task = pddl::Task::fromFiles(domain, problem);
    PluginLoader loader;
    PluginContext context;
    context.key_path = "planner " + planner;
    auto task_planner =
        loader.create<TaskPlanner>(planner, YAML::Node(YAML::NodeType::Map), context);
    const TaskPlanResult result = task_planner->plan(task, Deadline::in(time_limit));
    if (result.status == TaskPlanStatus::Error)
      throw PluginError("planner '" + planner + "': " + result.message);
    j = app::taskPlanJson(result);
  }
  return jsonToPython(j.dump());
}

/// A sampler plugin made by the loader with `settings` (a dict, `plugin` implied).
std::shared_ptr<ParameterSampler> makeSampler(const std::string& plugin, const py::object& settings,
                                              const std::vector<std::string>& paths) {
  PluginLoader::Options options;
  for (const auto& path : paths) options.paths.emplace_back(path);
  PluginLoader loader(options);
  addRegisteredSamplers(loader, registeredSamplers());
  YAML::Node node = settings.is_none() ? YAML::Node(YAML::NodeType::Map)
                                       : toYaml(settings, "make_sampler('" + plugin + "')");
  node["plugin"] = plugin;
  PluginContext context;
  context.key_path = "make_sampler('" + plugin + "')";
  PluginPtr<ParameterSampler> made = loader.create<ParameterSampler>(plugin, node, context);
  // A shared_ptr keeps the deleter, which keeps the plugin's library (or factory) alive.
  return std::shared_ptr<ParameterSampler>(std::move(made));
}

}  // namespace

void bindErrors(py::module_& m) {
  error_class =
      newErrorClass(m, "Error", PyExc_RuntimeError,
                    "Bad input or a broken setup; the message names the file, line or key.");
  config_error_class =
      newErrorClass(m, "ConfigError", error_class, "A config, scene or weights file is malformed.");
  plugin_error_class = newErrorClass(m, "PluginError", error_class,
                                     "A plugin could not be found, loaded or created.");
  model_error_class =
      newErrorClass(m, "ModelError", error_class, "A robot model (URDF, SRDF, mesh) is malformed.");
  pddl_error_class =
      newErrorClass(m, "PddlError", error_class, "A PDDL domain or problem is malformed.");
  py::register_exception_translator([](std::exception_ptr failure) {
    try {
      if (failure) std::rethrow_exception(failure);
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const PythonError& e) {
      e.restore();  // a Python sampler's own exception, raised again as itself
    } catch (const ConfigError& e) {
      setError(config_error_class, e);
    } catch (const PluginError& e) {
      setError(plugin_error_class, e);
    } catch (const ModelError& e) {
      setError(model_error_class, e);
    } catch (const PddlError& e) {
      setError(pddl_error_class, e);
    } catch (const Error& e) {
      setError(error_class, e);
    }
  });
}

}  // namespace refinery::python

PYBIND11_MODULE(_refinery, m) {
  using namespace refinery;
  using namespace refinery::python;
  m.doc() = "Refinery's C++ core; use the package `refinery`.";
  m.attr("__version__") = REFINERY_VERSION_STRING;
  m.attr("PLUGIN_ABI_VERSION") = REFINERY_PLUGIN_ABI_VERSION;
  bindErrors(m);
  bindSampleTypes(m);

  py::class_<LoadedConfig>(m, "Config", "A run config, read and checked (refinery.load_config)")
      .def_property_readonly("file", [](const LoadedConfig& c) { return c.file.string(); })
      .def_property_readonly("seed", [](const LoadedConfig& c) { return c.config.seed; })
      .def_property_readonly("robot", [](const LoadedConfig& c) { return c.config.robot.string(); })
      .def_property_readonly("srdf", [](const LoadedConfig& c) { return c.config.srdf.string(); })
      .def_property_readonly("weights",
                             [](const LoadedConfig& c) { return c.config.weights.string(); })
      .def_property_readonly(
          "samplers",
          [](const LoadedConfig& c) {
            std::map<std::string, std::string> out;
            for (const auto& [type, spec] : c.config.samplers) out[type] = spec.plugin;
            return out;
          },
          "parameter type -> sampler plugin name")
      .def_property_readonly("overrides",
                             [](const LoadedConfig& c) { return fromYaml(c.overrides); })
      .def("__repr__", [](const LoadedConfig& c) {
        return "<refinery.Config " + c.file.string() +
               (c.overrides.IsDefined() ? " with overrides>" : ">");
      });
  m.def("load_config", &loadConfig, py::arg("file"), py::arg("overrides") = py::none());
  m.def("plugins", &plugins, py::arg("paths") = std::vector<std::string>{},
        py::arg("verbose") = false);
  m.def("plan_pddl", &planPddl, py::arg("domain"), py::arg("problem"),
        py::arg("planner") = py::none(), py::arg("time_limit") = 0.0);
  m.def(
      "default_plugin", [](const std::string& key) { return defaultPlugin(key); }, py::arg("key"));
  py::class_<ParameterSampler, std::shared_ptr<ParameterSampler>>(
      m, "Sampler", "A sampler made by the plugin loader (refinery.make_sampler), C++ or Python")
      .def(
          "sample",
          [](ParameterSampler& s, const SampleContext& context, Rng& rng) {
            py::gil_scoped_release release;
            return s.sample(context, rng).values;
          },
          py::arg("context"), py::arg("rng"))
      .def(
          "sample_many",
          [](ParameterSampler& s, const SampleContext& context, Rng& rng, int n) {
            // n draws in a C++ loop, as a refiner makes them (for measuring the cost of one).
            py::gil_scoped_release release;
            Eigen::VectorXd last;
            for (int i = 0; i < n; ++i) last = s.sample(context, rng).values;
            return last;
          },
          py::arg("context"), py::arg("rng"), py::arg("n"))
      .def_property_readonly("can_enumerate", &ParameterSampler::canEnumerate)
      .def("enumerate", [](const ParameterSampler& s, const SampleContext& context) {
        std::vector<Eigen::VectorXd> out;
        for (auto& value : s.enumerate(context)) out.push_back(std::move(value.values));
        return out;
      });
  m.def("make_sampler", &makeSampler, py::arg("plugin"), py::arg("settings") = py::none(),
        py::arg("paths") = std::vector<std::string>{});
  bindRun(m);
  bindMotion(m);
  bindRobot(m);
}
