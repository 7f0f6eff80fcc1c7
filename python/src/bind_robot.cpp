// refinery.RobotModel: a URDF (and its SRDF) read by core's robot model, with forward and
// inverse kinematics — what `refinery robot` shows, as numpy arrays.
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "refinery/error.h"
#include "refinery/inverse_kinematics.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"

namespace py = pybind11;

namespace refinery::python {

namespace {

/// The model, shared: IK solvers keep a hold on it.
struct PyRobot {
  std::shared_ptr<const RobotModel> model;

  Eigen::VectorXd checked(const Eigen::VectorXd& q) const {
    if (q.size() != model->variableCount()) {
      throw py::value_error("expected " + std::to_string(model->variableCount()) +
                            " joint values (RobotModel.variable_names), got " +
                            std::to_string(q.size()));
    }
    return q;
  }
  int link(const std::string& name) const {
    const int index = model->linkIndex(name);
    if (index < 0) throw ModelError(model->urdfPath().string() + ": no link named '" + name + "'");
    return index;
  }
};

PyRobot load(const std::string& urdf, const std::optional<std::string>& srdf, bool meshes) {
  RobotLoadOptions options;
  if (srdf) options.srdf = *srdf;
  options.load_meshes = meshes;
  py::gil_scoped_release release;
  return PyRobot{RobotModel::load(urdf, options)};
}

}  // namespace

void bindRobot(py::module_& m) {
  py::class_<PyRobot>(m, "RobotModel",
                      "A robot read from URDF (and SRDF: groups, end effectors); immutable")
      .def(py::init(&load), py::arg("urdf"), py::arg("srdf") = py::none(),
           py::arg("load_meshes") = true)
      .def_property_readonly("name", [](const PyRobot& r) { return r.model->name(); })
      .def_property_readonly("urdf", [](const PyRobot& r) { return r.model->urdfPath().string(); })
      .def_property_readonly("srdf", [](const PyRobot& r) { return r.model->srdfPath().string(); })
      .def_property_readonly("variable_names",
                             [](const PyRobot& r) { return r.model->variableNames(); })
      .def_property_readonly("lower_limits",
                             [](const PyRobot& r) {
                               Eigen::VectorXd out(r.model->variableCount());
                               for (int i = 0; i < out.size(); ++i)
                                 out[i] = r.model->variableLimits()[i].lower;
                               return out;
                             })
      .def_property_readonly("upper_limits",
                             [](const PyRobot& r) {
                               Eigen::VectorXd out(r.model->variableCount());
                               for (int i = 0; i < out.size(); ++i)
                                 out[i] = r.model->variableLimits()[i].upper;
                               return out;
                             })
      .def_property_readonly("links",
                             [](const PyRobot& r) {
                               std::vector<std::string> out;
                               for (const auto& l : r.model->links()) out.push_back(l.name);
                               return out;
                             })
      .def_property_readonly("joints",
                             [](const PyRobot& r) {
                               std::vector<std::string> out;
                               for (const auto& j : r.model->joints()) out.push_back(j.name);
                               return out;
                             })
      .def_property_readonly(
          "groups",
          [](const PyRobot& r) {
            std::map<std::string, std::vector<std::string>> out;
            for (const auto& g : r.model->groups()) {
              auto& names = out[g.name];
              for (int v : g.variables) names.push_back(r.model->variableNames()[v]);
            }
            return out;
          },
          "SRDF group -> its variables, in chain order")
      .def(
          "tip_link",
          [](const PyRobot& r, const std::string& group) { return r.model->group(group).tip_link; },
          py::arg("group"), "the link a chain group ends at (what ik() places by default)")
      .def_property_readonly("end_effectors",
                             [](const PyRobot& r) {
                               std::map<std::string, std::string> out;
                               for (const auto& e : r.model->endEffectors())
                                 out[e.name] = e.parent_group;
                               return out;
                             })
      .def_property_readonly("default_positions",
                             [](const PyRobot& r) { return r.model->defaultPositions(); })
      .def(
          "fk",
          [](const PyRobot& r, const Eigen::VectorXd& q) {
            std::vector<Pose> poses;
            r.model->forwardKinematics(r.checked(q), poses);
            std::map<std::string, Eigen::Matrix4d> out;
            for (std::size_t i = 0; i < poses.size(); ++i)
              out[r.model->links()[i].name] = poses[i].matrix();
            return out;
          },
          py::arg("q"), "world pose (4x4) of every link for joint values q")
      .def(
          "link_pose",
          [](const PyRobot& r, const Eigen::VectorXd& q, const std::string& link) {
            std::vector<Pose> poses;
            r.model->forwardKinematics(r.checked(q), poses);
            return Eigen::Matrix4d(poses[static_cast<std::size_t>(r.link(link))].matrix());
          },
          py::arg("q"), py::arg("link"))
      .def(
          "jacobian",
          [](const PyRobot& r, const Eigen::VectorXd& q, const std::string& link) {
            return r.model->jacobian(r.checked(q), r.link(link));
          },
          py::arg("q"), py::arg("link"), "6 x n: linear then angular velocity, world frame")
      .def(
          "ik",
          [](const PyRobot& r, const std::string& group, const Eigen::Matrix4d& target,
             const std::optional<Eigen::VectorXd>& seed, std::uint64_t rng_seed,
             const std::string& tip_link, bool orientation) -> std::optional<Eigen::VectorXd> {
            IkOptions options;
            options.tip_link = tip_link;
            options.orientation = orientation;
            const IkSolver solver(r.model, group, options);
            Pose pose;
            pose.matrix() = target;
            Rng rng(rng_seed);
            const Eigen::VectorXd start = seed ? r.checked(*seed) : r.model->defaultPositions();
            py::gil_scoped_release release;
            const IkResult result = solver.solve(pose, start, rng);
            if (!result.solved()) return std::nullopt;
            return result.positions;
          },
          py::arg("group"), py::arg("target"), py::arg("seed") = py::none(),
          py::arg("rng_seed") = 0, py::arg("tip_link") = "", py::arg("orientation") = true,
          "joint values (all of the robot's) that put the group's tip at target (4x4), or None");
}

}  // namespace refinery::python
