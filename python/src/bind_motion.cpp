// refinery.plan_motion: the CLI's `motion` without the printing (apps/lib/motion): one
// query in a Refinery scene or a MoveIt PlanningScene, from a MoveIt MotionPlanRequest or
// start and goal arrays, with the GIL released while it plans.
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "motion/motion_query.h"
#include "refinery/plugin_loader.h"
#include "yaml_python.h"

namespace py = pybind11;

namespace refinery::python {

namespace {

app::PluginChoice choice(const std::string& plugin, const py::object& settings,
                         const std::string& key_path) {
  app::PluginChoice out{plugin, {}, "", key_path};
  if (!settings.is_none()) out.settings = toYaml(settings, key_path);
  return out;
}

py::object planMotion(const std::string& robot, const std::optional<std::string>& group,
                      const std::optional<std::string>& scene,
                      const std::optional<std::string>& request,
                      const std::optional<Eigen::VectorXd>& start,
                      const std::optional<Eigen::VectorXd>& goal,
                      const std::optional<std::string>& srdf, const std::string& planner,
                      const py::object& planner_settings, const std::string& collision,
                      const py::object& collision_settings,
                      const std::optional<std::string>& validate_with, std::uint64_t seed,
                      double time_limit) {
  app::MotionQuery query;
  query.robot = robot;
  if (srdf) query.srdf = *srdf;
  if (scene) query.scene = *scene;
  if (request) query.request = *request;
  if (group) query.group = *group;
  query.start = start;
  query.goal = goal;
  query.planner = choice(planner, planner_settings, "planner_settings");
  query.collision = choice(collision, collision_settings, "collision_settings");
  if (validate_with) query.validate_with = *validate_with;
  query.seed = seed;
  query.time_limit = time_limit;
  std::string json;
  {
    py::gil_scoped_release release;
    const app::ResolvedQuery resolved = app::resolveQuery(query);
    PluginLoader loader(PluginLoader::Options{});
    json = app::planQuery(query, resolved, loader).json().dump();
  }
  return jsonToPython(json);
}

}  // namespace

void bindMotion(py::module_& m) {
  m.def("_plan_motion", &planMotion, py::arg("robot"), py::arg("group") = py::none(),
        py::arg("scene") = py::none(), py::arg("request") = py::none(),
        py::arg("start") = py::none(), py::arg("goal") = py::none(), py::arg("srdf") = py::none(),
        py::arg("planner") = "ompl", py::arg("planner_settings") = py::none(),
        py::arg("collision") = "bullet", py::arg("collision_settings") = py::none(),
        py::arg("validate_with") = py::none(), py::arg("seed") = 1, py::arg("time_limit") = 0.0);
}

}  // namespace refinery::python
