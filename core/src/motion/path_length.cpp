#include "refinery/path_length.h"

#include <cmath>
#include <limits>
#include <vector>

namespace refinery {

namespace {

constexpr double kTiny = 1e-9;

double wrapped(double d) {
  return std::remainder(d, 2.0 * M_PI);
}

JointType typeOf(int variable, const RobotModel& model) {
  return model.joints()[static_cast<std::size_t>(model.variableJoint(variable))].type;
}

// Where in the group's order a planar base's (x, y, theta) start: a planar joint's three
// variables, or a group of exactly two prismatic joints and a rotation (a base modelled
// joint by joint, as pr2_lite's). -1 for any other group.
int planarOffset(const JointGroup& group, const RobotModel& model) {
  for (const RobotJoint& joint : model.joints()) {
    if (joint.type != JointType::Planar || joint.first_variable < 0) continue;
    for (std::size_t i = 0; i + 2 < group.variables.size(); ++i)
      if (group.variables[i] == joint.first_variable) return static_cast<int>(i);
  }
  if (group.variables.size() != 3) return -1;
  const JointType theta = typeOf(group.variables[2], model);
  const bool by_joints = typeOf(group.variables[0], model) == JointType::Prismatic &&
                         typeOf(group.variables[1], model) == JointType::Prismatic &&
                         (theta == JointType::Revolute || theta == JointType::Continuous);
  return by_joints ? 0 : -1;
}

}  // namespace

double PathLength::ratio() const {
  if (straight > kTiny) return length / straight;
  return length > kTiny ? std::numeric_limits<double>::infinity() : 1.0;
}

PathLength pathLength(const Trajectory& trajectory, const RobotModel& model) {
  const JointGroup& group = model.group(trajectory.group);
  const auto& limits = model.variableLimits();
  std::vector<bool> unbounded_angle(group.variables.size(), false);
  for (std::size_t i = 0; i < group.variables.size(); ++i) {
    const int v = group.variables[i];
    unbounded_angle[i] =
        typeOf(v, model) == JointType::Continuous && !limits[static_cast<std::size_t>(v)].bounded;
  }
  const int planar = planarOffset(group, model);
  PathLength out;
  out.planar_base = planar >= 0;
  // The distance between two of the group's points, and (planar base) the turn between them.
  auto step = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double* turn) {
    if (planar >= 0) {
      *turn = std::abs(wrapped(b[planar + 2] - a[planar + 2]));
      return std::hypot(b[planar] - a[planar], b[planar + 1] - a[planar + 1]);
    }
    double sum = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      const double d =
          unbounded_angle[static_cast<std::size_t>(i)] ? wrapped(b[i] - a[i]) : b[i] - a[i];
      sum += d * d;
    }
    *turn = 0.0;
    return std::sqrt(sum);
  };
  const auto& w = trajectory.waypoints;
  if (w.size() < 2) return out;
  double turn = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    out.length += step(w[i - 1], w[i], &turn);
    out.rotation += turn;
  }
  out.straight = step(w.front(), w.back(), &turn);
  return out;
}

}  // namespace refinery
