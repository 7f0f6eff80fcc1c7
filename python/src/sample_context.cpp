#include "sample_context.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "refinery/parameter_sampler.h"
#include "refinery/plan_steps.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/rng.h"
#include "refinery/scene.h"

namespace py = pybind11;

namespace refinery::python {

namespace {

Eigen::Matrix4d matrixOf(const Pose& pose) {
  return pose.matrix();
}

template <class T>
py::list referencesTo(const std::vector<T>* items, py::handle owner) {
  py::list out;
  if (items == nullptr) return out;
  for (const T& item : *items)
    out.append(py::cast(&item, py::return_value_policy::reference_internal, owner));
  return out;
}

}  // namespace

void bindSampleTypes(py::module_& m) {
  py::class_<Bounds>(m, "Bounds", "An axis-aligned box in the parameter's own coordinates.")
      .def(py::init([](Eigen::VectorXd lower, Eigen::VectorXd upper) {
             return Bounds{std::move(lower), std::move(upper)};
           }),
           py::arg("lower"), py::arg("upper"))
      // Copies: a view into the refiner's own bounds would outlive them in a sampler
      // that keeps what it was given.
      .def_property_readonly("lower", [](const Bounds& b) { return Eigen::VectorXd(b.lower); })
      .def_property_readonly("upper", [](const Bounds& b) { return Eigen::VectorXd(b.upper); })
      .def_property_readonly("dimension", &Bounds::dimension)
      .def("contains", &Bounds::contains, py::arg("x"), py::arg("tolerance") = 0.0);

  py::class_<Rng>(m, "Rng",
                  "The run's seeded random numbers. Draw from this (not numpy's or Python's "
                  "own generators) so that a run stays reproducible from (config, seed).")
      .def(py::init<std::uint64_t>(), py::arg("seed") = 0)
      .def_property_readonly("seed", &Rng::seed)
      .def("next", &Rng::next, "64 random bits")
      .def("uniform01", &Rng::uniform01, "uniform in [0, 1)")
      .def("uniform", py::overload_cast<double, double>(&Rng::uniform), py::arg("low"),
           py::arg("high"), "uniform in [low, high)")
      .def(
          "uniform",
          [](Rng& rng, const Eigen::VectorXd& low, const Eigen::VectorXd& high) {
            if (low.size() != high.size()) throw py::value_error("low and high differ in size");
            Eigen::VectorXd out(low.size());
            for (Eigen::Index i = 0; i < low.size(); ++i) out[i] = rng.uniform(low[i], high[i]);
            return out;
          },
          py::arg("low"), py::arg("high"), "one uniform draw per element, in [low, high)")
      .def("normal", py::overload_cast<double, double>(&Rng::normal), py::arg("mean") = 0.0,
           py::arg("stddev") = 1.0)
      .def("index", &Rng::index, py::arg("n"), "uniform integer in [0, n)")
      .def("bernoulli", &Rng::bernoulli, py::arg("p"))
      .def("fork", py::overload_cast<std::uint64_t>(&Rng::fork, py::const_), py::arg("stream"))
      .def("fork", py::overload_cast<std::string_view>(&Rng::fork, py::const_), py::arg("stream"));

  py::class_<SceneBody>(m, "SceneBody")
      .def_readonly("name", &SceneBody::name)
      .def_property_readonly("kind",
                             [](const SceneBody& b) { return std::string(toString(b.kind)); })
      .def_property_readonly(
          "pose", [](const SceneBody& b) { return matrixOf(b.pose); }, "initial world pose, 4x4")
      .def_readonly("bottom_offset", &SceneBody::bottom_offset);
  py::class_<SceneRegion>(m, "SceneRegion")
      .def_readonly("name", &SceneRegion::name)
      .def_readonly("on", &SceneRegion::on)
      .def("contains", &SceneRegion::contains, py::arg("point"), py::arg("tolerance") = 1e-3);
  py::class_<Scene>(m, "Scene")
      .def_property_readonly(
          "bodies",
          [](py::object self) { return referencesTo(&self.cast<const Scene&>().bodies(), self); })
      .def_property_readonly(
          "regions",
          [](py::object self) { return referencesTo(&self.cast<const Scene&>().regions(), self); })
      .def("body", &Scene::body, py::arg("name"), py::return_value_policy::reference_internal);
  py::class_<SceneState>(m, "SceneState", "Where the scene's bodies are at the plan's start")
      .def(
          "pose",
          [](const SceneState& s, const std::string& body) { return matrixOf(s.pose(body)); },
          py::arg("body"), "world pose of a body, 4x4")
      .def("held_by", &SceneState::heldBy, py::arg("link"));

  py::class_<PlanParameter>(m, "PlanParameter")
      .def_readonly("name", &PlanParameter::name)
      .def_readonly("type", &PlanParameter::type)
      .def_readonly("target", &PlanParameter::target)
      .def_readonly("role", &PlanParameter::role)
      .def_readonly("bounds", &PlanParameter::bounds)
      .def_property_readonly("frame", [](const PlanParameter& p) { return matrixOf(p.frame); })
      .def_readonly("fixed", &PlanParameter::fixed)
      .def_readonly("assigned", &PlanParameter::assigned)
      .def_property_readonly("value", [](const PlanParameter& p) { return p.value.values; });
  py::class_<StepArgument>(m, "StepArgument")
      .def_readonly("name", &StepArgument::name)
      .def_readonly("type", &StepArgument::type)
      .def_readonly("role", &StepArgument::role)
      .def_readonly("parameter", &StepArgument::parameter);
  py::class_<PlanStepInfo>(m, "PlanStep")
      .def_readonly("action", &PlanStepInfo::action)
      .def_readonly("arguments", &PlanStepInfo::arguments)
      .def_property_readonly("text", &PlanStepInfo::text)
      .def("binds", &PlanStepInfo::binds, py::arg("parameter"));

  py::class_<SampleContext>(m, "SampleContext",
                            "What a sampler is given; valid during the call only.")
      .def(py::init([](std::string type, Bounds bounds, std::string target) {
             SampleContext c;
             c.parameter = type + "_" + target;
             c.type = std::move(type);
             c.target = std::move(target);
             c.bounds = std::move(bounds);
             return c;
           }),
           py::arg("type"), py::arg("bounds"), py::arg("target") = "",
           "A context without scene or plan, for trying a sampler out")
      .def_readonly("parameter", &SampleContext::parameter)
      .def_readonly("type", &SampleContext::type)
      .def_readonly("target", &SampleContext::target)
      .def_readonly("role", &SampleContext::role)
      .def_readonly("bounds", &SampleContext::bounds)
      .def_property_readonly(
          "frame", [](const SampleContext& c) { return matrixOf(c.frame); },
          "world pose of the bounds' frame, 4x4")
      .def_property_readonly(
          "scene", [](const SampleContext& c) { return c.scene; },
          py::return_value_policy::reference)
      .def_property_readonly(
          "state", [](const SampleContext& c) { return c.state; },
          py::return_value_policy::reference)
      .def_property_readonly("parameters",
                             [](py::object self) {
                               return referencesTo(self.cast<const SampleContext&>().parameters,
                                                   self);
                             })
      .def_readonly("index", &SampleContext::index)
      .def_property_readonly("steps", [](py::object self) {
        return referencesTo(self.cast<const SampleContext&>().steps, self);
      });
}

}  // namespace refinery::python
