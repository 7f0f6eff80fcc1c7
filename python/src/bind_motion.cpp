// refinery.plan_motion: the CLI's `motion` without the printing (apps/lib/motion): one
// query in a Refinery scene or a MoveIt PlanningScene, from a MoveIt MotionPlanRequest or
// start and goal arrays, with the GIL released while it plans; and CollisionChecker, the
// same robot and scene asked about single configurations or (n, dof) arrays of them.
#include <filesystem>
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "motion/collision_checker.h"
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

/// The robot, scene and request of a query, as both Python entry points take them.
app::MotionQuery queryOf(const std::filesystem::path& robot,
                         const std::optional<std::string>& group,
                         const std::optional<std::filesystem::path>& scene,
                         const std::optional<std::filesystem::path>& request,
                         const std::optional<std::filesystem::path>& srdf) {
  app::MotionQuery query;
  query.robot = robot;
  if (group) query.group = *group;
  if (srdf) query.srdf = *srdf;
  if (scene) query.scene = *scene;
  if (request) query.request = *request;
  return query;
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
  app::MotionQuery query = queryOf(robot, group, scene, request, srdf);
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

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Each row of `q` (n x dof) through `f`, with the GIL released.
template <class T, class F>
std::vector<T> eachRow(const Eigen::Ref<const RowMatrix>& q, F&& f) {
  std::vector<T> out(static_cast<std::size_t>(q.rows()));
  py::gil_scoped_release release;
  for (Eigen::Index i = 0; i < q.rows(); ++i)
    out[static_cast<std::size_t>(i)] = f(Eigen::VectorXd(q.row(i).transpose()));
  return out;
}

std::unique_ptr<app::CollisionChecker> makeChecker(
    const std::filesystem::path& robot, const std::string& group,
    const std::optional<std::filesystem::path>& scene,
    const std::optional<std::filesystem::path>& request,
    const std::optional<std::filesystem::path>& srdf, const std::string& collision,
    const py::object& collision_settings) {
  app::MotionQuery query = queryOf(robot, group, scene, request, srdf);
  query.collision = choice(collision, collision_settings, "collision_settings");
  py::gil_scoped_release release;
  return std::make_unique<app::CollisionChecker>(query);
}

}  // namespace

void bindMotion(py::module_& m) {
  py::class_<app::CollisionChecker>(
      m, "CollisionChecker",
      "A robot in a scene (Refinery's or a MoveIt PlanningScene), asked about one group's "
      "values: in_collision, distance, contacts; each takes one configuration (dof,) or many "
      "(n, dof)")
      .def(py::init(&makeChecker), py::arg("robot"), py::arg("group"),
           py::arg("scene") = py::none(), py::arg("request") = py::none(),
           py::arg("srdf") = py::none(), py::arg("collision") = "fcl",
           py::arg("collision_settings") = py::none())
      .def_property_readonly("variables", &app::CollisionChecker::variables,
                             "the group's variables, in the order q lists them")
      .def(
          "in_collision",
          [](app::CollisionChecker& c, const Eigen::VectorXd& q) {
            py::gil_scoped_release release;
            return c.inCollision(q);
          },
          py::arg("q"), "whether the robot collides with the group at q (dof,)")
      .def(
          "in_collision_many",
          [](app::CollisionChecker& c, const Eigen::Ref<const RowMatrix>& q) {
            const auto hits = eachRow<char>(q, [&](const Eigen::VectorXd& row) {
              return static_cast<char>(c.inCollision(row));
            });
            py::array_t<bool> out(static_cast<py::ssize_t>(hits.size()));
            for (std::size_t i = 0; i < hits.size(); ++i)
              out.mutable_at(static_cast<py::ssize_t>(i)) = hits[i] != 0;
            return out;
          },
          py::arg("q"), "in_collision of each row of q (n, dof), as a bool array")
      .def(
          "distance",
          [](app::CollisionChecker& c, const Eigen::VectorXd& q) {
            py::gil_scoped_release release;
            return c.distance(q);
          },
          py::arg("q"), "least distance from a robot link to a scene body at q (negative: overlap)")
      .def(
          "distance_many",
          [](app::CollisionChecker& c, const Eigen::Ref<const RowMatrix>& q) {
            const auto d =
                eachRow<double>(q, [&](const Eigen::VectorXd& row) { return c.distance(row); });
            return Eigen::VectorXd(
                Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size())));
          },
          py::arg("q"), "distance of each row of q (n, dof)")
      .def(
          "contacts",
          [](app::CollisionChecker& c, const Eigen::VectorXd& q) {
            py::gil_scoped_release release;
            return c.contacts(q);
          },
          py::arg("q"), "the colliding pairs (a, b) at q");

  m.def("_plan_motion", &planMotion, py::arg("robot"), py::arg("group") = py::none(),
        py::arg("scene") = py::none(), py::arg("request") = py::none(),
        py::arg("start") = py::none(), py::arg("goal") = py::none(), py::arg("srdf") = py::none(),
        py::arg("planner") = "ompl", py::arg("planner_settings") = py::none(),
        py::arg("collision") = "bullet", py::arg("collision_settings") = py::none(),
        py::arg("validate_with") = py::none(), py::arg("seed") = 1, py::arg("time_limit") = 0.0);
}

}  // namespace refinery::python
