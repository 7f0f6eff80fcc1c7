#include "python_sampler.h"

#include <type_traits>

#include <pybind11/eigen.h>

#include "refinery/config.h"
#include "yaml_python.h"

namespace py = pybind11;

namespace refinery::python {

PythonError::PythonError(const std::string& message, py::error_already_set error)
    : PluginError(message), error_(std::make_shared<py::error_already_set>(std::move(error))) {}

PythonError::~PythonError() = default;

void PythonError::restore() const {
  error_->restore();
}

namespace {

py::module_ bindingModule() {
  return py::module_::import("refinery._refinery");
}

std::string describePython(py::error_already_set& error) {
  std::string text = py::str(error.type().attr("__name__")).cast<std::string>();
  const std::string value = py::str(error.value()).cast<std::string>();
  return value.empty() ? text : text + ": " + value;
}

}  // namespace

void rethrowPython(py::error_already_set& error, const std::string& where) {
  const py::module_ module = bindingModule();
  // Most derived first: ConfigError and the others are subclasses of Error.
  if (error.matches(module.attr("ConfigError"))) throw ConfigError(py::str(error.value()));
  if (error.matches(module.attr("ModelError"))) throw ModelError(py::str(error.value()));
  if (error.matches(module.attr("PddlError"))) throw PddlError(py::str(error.value()));
  // The message first: the argument that moves `error` may be evaluated before it.
  const std::string message = where + ": " + describePython(error);
  throw PythonError(message, std::move(error));
}

namespace {

/// The bound methods of one Python sampler, fetched once (a lookup per call would add to
/// the cost of every sample), released under the GIL.
struct PythonCalls {
  py::object instance;
  py::object sample;
  std::string label;

  PythonCalls(py::object object, std::string name)
      : instance(std::move(object)), sample(instance.attr("sample")), label(std::move(name)) {}

  ParameterValue callSample(const SampleContext& context, Rng& rng) const {
    py::gil_scoped_acquire gil;
    py::object result;
    try {
      result = sample(py::cast(&context, py::return_value_policy::reference),
                      py::cast(&rng, py::return_value_policy::reference));
    } catch (py::error_already_set& e) {
      rethrowPython(e, label + ": sample()");
    }
    return toValue(result, "sample()");
  }

  ParameterValue toValue(const py::handle& result, const std::string& method) const {
    try {
      ParameterValue value;
      value.values = result.cast<Eigen::VectorXd>();
      return value;
    } catch (const py::cast_error&) {
      throw PluginError(label + ": " + method +
                        " must return a 1-D sequence of numbers (a numpy array), got " +
                        py::repr(result).cast<std::string>());
    }
  }

  bool canEnumerate() const {
    py::gil_scoped_acquire gil;
    try {
      py::object answer = instance.attr("can_enumerate");
      if (PyCallable_Check(answer.ptr())) answer = answer();
      return answer.cast<bool>();
    } catch (py::error_already_set& e) {
      rethrowPython(e, label + ": can_enumerate()");
    }
  }

  std::vector<ParameterValue> enumerate(const SampleContext& context) const {
    py::gil_scoped_acquire gil;
    py::object listed;
    try {
      listed = instance.attr("enumerate")(py::cast(&context, py::return_value_policy::reference));
    } catch (py::error_already_set& e) {
      rethrowPython(e, label + ": enumerate()");
    }
    std::vector<ParameterValue> values;
    for (const auto& item : listed) values.push_back(toValue(item, "enumerate()"));
    return values;
  }

  /// Calls `method` with `args` (C++ values, converted under the GIL) and converts its
  /// result to R (void: ignored); Python errors are rethrown as core errors.
  template <class R, class... Args>
  R call(const char* method, const Args&... args) const {
    py::gil_scoped_acquire gil;
    try {
      py::object result = instance.attr(method)(args...);
      if constexpr (std::is_void_v<R>) {
        return;
      } else {
        return fromPython<R>(result);
      }
    } catch (py::error_already_set& e) {
      rethrowPython(e, label + ": " + method + "()");
    }
  }

  template <class R>
  R fromPython(const py::object& result) const {
    if constexpr (std::is_same_v<R, YAML::Node>) {
      return toYaml(result, label + ": save()");
    } else {
      try {
        return result.cast<R>();
      } catch (const py::cast_error&) {
        throw PluginError(label + ": returned " + py::repr(result).cast<std::string>() +
                          ", which is not a number");
      }
    }
  }

  ~PythonCalls() {
    py::gil_scoped_acquire gil;
    sample = py::object();
    instance = py::object();
  }
};

class PythonSampler final : public ParameterSampler {
 public:
  explicit PythonSampler(std::unique_ptr<PythonCalls> calls) : calls_(std::move(calls)) {}
  ParameterValue sample(const SampleContext& context, Rng& rng) override {
    return calls_->callSample(context, rng);
  }
  bool canEnumerate() const override { return calls_->canEnumerate(); }
  std::vector<ParameterValue> enumerate(const SampleContext& context) const override {
    if (!canEnumerate()) return ParameterSampler::enumerate(context);  // throws PluginError
    return calls_->enumerate(context);
  }

 private:
  std::unique_ptr<PythonCalls> calls_;
};

class PythonLearnableSampler final : public LearnableSampler {
 public:
  explicit PythonLearnableSampler(std::unique_ptr<PythonCalls> calls) : calls_(std::move(calls)) {}
  ParameterValue sample(const SampleContext& context, Rng& rng) override {
    return calls_->callSample(context, rng);
  }
  bool canEnumerate() const override { return calls_->canEnumerate(); }
  std::vector<ParameterValue> enumerate(const SampleContext& context) const override {
    if (!canEnumerate()) return ParameterSampler::enumerate(context);
    return calls_->enumerate(context);
  }
  void observe(double reward) override { calls_->call<void>("observe", reward); }
  void update(double step_size) override { calls_->call<void>("update", step_size); }
  double logDensity(const SampleContext& context, const Eigen::VectorXd& x) const override {
    return calls_->call<double>("log_density", &context, x);
  }
  YAML::Node save() const override { return calls_->call<YAML::Node>("save"); }
  void load(const YAML::Node& weights, const std::string& source) override {
    py::gil_scoped_acquire gil;
    const py::object converted = fromYaml(weights);
    calls_->call<void>("load", converted, source);
  }

 private:
  std::unique_ptr<PythonCalls> calls_;
};

}  // namespace

std::unique_ptr<ParameterSampler> wrapPythonSampler(py::object instance, const std::string& label) {
  const py::module_ package = py::module_::import("refinery");
  if (!py::isinstance(instance, package.attr("ParameterSampler"))) {
    throw PluginError(label + ": made a " +
                      py::str(py::type::of(instance).attr("__qualname__")).cast<std::string>() +
                      ", not a refinery.ParameterSampler (subclass refinery.ParameterSampler "
                      "or refinery.LearnableSampler)");
  }
  const bool learnable = py::isinstance(instance, package.attr("LearnableSampler"));
  auto calls = std::make_unique<PythonCalls>(std::move(instance), label);
  if (learnable) return std::make_unique<PythonLearnableSampler>(std::move(calls));
  return std::make_unique<PythonSampler>(std::move(calls));
}

PythonSamplerFactory::PythonSamplerFactory(std::string name, py::object factory)
    : name_(std::move(name)), factory_(std::make_unique<py::object>(std::move(factory))) {
  const py::object module = py::getattr(*factory_, "__module__", py::str("?"));
  const py::object qualname = py::getattr(*factory_, "__qualname__", py::repr(*factory_));
  origin_ =
      "python:" + py::str(module).cast<std::string>() + "." + py::str(qualname).cast<std::string>();
  const py::object doc = py::getattr(*factory_, "__doc__", py::none());
  if (!doc.is_none()) {
    const std::string text = py::str(doc).cast<std::string>();
    const auto first = text.find_first_not_of(" \n\t");
    if (first != std::string::npos)
      description_ = text.substr(first, text.find('\n', first) - first);
  }
}

PythonSamplerFactory::~PythonSamplerFactory() {
  py::gil_scoped_acquire gil;
  factory_.reset();
}

std::unique_ptr<ParameterSampler> PythonSamplerFactory::create(const std::string& name,
                                                               const YAML::Node& config,
                                                               const PluginContext& context) const {
  py::gil_scoped_acquire gil;
  ConfigReader reader(config, context.config_file, context.key_path);
  reader.allow("plugin");
  py::dict kwargs;
  const py::object defaults = py::getattr(*factory_, "settings", py::dict());
  if (!py::isinstance<py::dict>(defaults)) {
    throw PluginError(origin_ +
                      ": `settings` must be a dict of the keys it takes and their defaults");
  }
  for (const auto& item : defaults.cast<py::dict>()) {
    const std::string key = py::str(item.first).cast<std::string>();
    reader.allow(key);
    if (reader.has(key)) kwargs[py::str(key)] = fromYaml(reader.node()[key]);
  }
  reader.finish();  // any other key is an error that names its line and the valid keys
  const std::string label = (context.key_path.empty() ? std::string() : context.key_path + ": ") +
                            "Python sampler '" + name + "' (" + origin_ + ")";
  py::object instance;
  try {
    instance = (*factory_)(**kwargs);
  } catch (py::error_already_set& e) {
    rethrowPython(e, label);
  }
  return wrapPythonSampler(std::move(instance), label);
}

std::vector<RegisteredSampler> registeredSamplers() {
  std::vector<RegisteredSampler> out;
  const py::dict registry = py::module_::import("refinery").attr("_registered_samplers");
  for (const auto& item : registry) {
    const std::string name = py::str(item.first).cast<std::string>();
    out.push_back({name, std::make_shared<const PythonSamplerFactory>(
                             name, py::reinterpret_borrow<py::object>(item.second))});
  }
  return out;
}

void addRegisteredSamplers(PluginLoader& loader, const std::vector<RegisteredSampler>& samplers) {
  for (const auto& sampler : samplers) {
    loader.addFactory(PluginInterface::Sampler, sampler.name, sampler.factory,
                      sampler.factory->origin());
  }
}

}  // namespace refinery::python
