// RobotModel accessors and kinematics (forward kinematics and the geometric Jacobian).
#include <cmath>
#include <string>

#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "robot_model_impl.h"

namespace refinery {

namespace {

int lookup(const std::unordered_map<std::string, int>& index, std::string_view name) {
  const auto it = index.find(std::string(name));
  return it == index.end() ? -1 : it->second;
}

}  // namespace

std::shared_ptr<const RobotModel> RobotModelBuilder::make(std::unique_ptr<RobotModel::Impl> impl) {
  return std::shared_ptr<const RobotModel>(new RobotModel(std::move(impl)));
}

RobotModel::RobotModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotModel::~RobotModel() = default;

std::shared_ptr<const RobotModel> RobotModel::load(const std::filesystem::path& urdf,
                                                   const RobotLoadOptions& options) {
  return RobotModelBuilder::make(detail::loadRobotImpl(urdf, options));
}

const std::string& RobotModel::name() const {
  return impl_->name;
}
const std::filesystem::path& RobotModel::urdfPath() const {
  return impl_->urdf_path;
}
const std::filesystem::path& RobotModel::srdfPath() const {
  return impl_->srdf_path;
}
const SrdfDocument& RobotModel::srdf() const {
  return impl_->srdf;
}
const std::vector<RobotLink>& RobotModel::links() const {
  return impl_->links;
}
const std::vector<RobotJoint>& RobotModel::joints() const {
  return impl_->joints;
}
int RobotModel::rootLink() const {
  return 0;
}
int RobotModel::linkIndex(std::string_view name) const {
  return lookup(impl_->link_index, name);
}
int RobotModel::jointIndex(std::string_view name) const {
  return lookup(impl_->joint_index, name);
}
int RobotModel::variableIndex(std::string_view name) const {
  return lookup(impl_->variable_index, name);
}
int RobotModel::variableCount() const {
  return static_cast<int>(impl_->variable_names.size());
}
const std::vector<std::string>& RobotModel::variableNames() const {
  return impl_->variable_names;
}
const std::vector<VariableLimits>& RobotModel::variableLimits() const {
  return impl_->limits;
}
int RobotModel::variableJoint(int variable) const {
  return impl_->variable_joint.at(static_cast<std::size_t>(variable));
}
Eigen::VectorXd RobotModel::defaultPositions() const {
  return impl_->default_positions;
}
const std::vector<JointGroup>& RobotModel::groups() const {
  return impl_->groups;
}
const std::vector<EndEffector>& RobotModel::endEffectors() const {
  return impl_->end_effectors;
}

bool RobotModel::hasGroup(std::string_view name) const {
  for (const auto& g : impl_->groups)
    if (g.name == name) return true;
  return false;
}

const JointGroup& RobotModel::group(std::string_view name) const {
  for (const auto& g : impl_->groups)
    if (g.name == name) return g;
  std::string known;
  for (const auto& g : impl_->groups) known += (known.empty() ? "" : ", ") + g.name;
  const std::string where =
      impl_->srdf_path.empty() ? impl_->urdf_path.string() : impl_->srdf_path.string();
  throw ModelError(where + ": robot '" + impl_->name + "' has no group '" + std::string(name) +
                   "' (groups: " + (known.empty() ? "none" : known) + ")");
}

std::vector<std::pair<std::string, double>> RobotModel::groupState(std::string_view group_name,
                                                                   std::string_view state) const {
  group(group_name);  // throws for an unknown group
  for (const auto& gs : impl_->srdf.group_states) {
    if (gs.group != group_name || gs.name != state) continue;
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [joint_name, values] : gs.joint_values) {
      const RobotJoint& joint = impl_->joints[static_cast<std::size_t>(jointIndex(joint_name))];
      for (int i = 0; i < joint.variable_count && i < static_cast<int>(values.size()); ++i)
        out.emplace_back(impl_->variable_names[static_cast<std::size_t>(joint.first_variable + i)],
                         values[static_cast<std::size_t>(i)]);
    }
    return out;
  }
  std::string known;
  for (const auto& gs : impl_->srdf.group_states)
    if (gs.group == group_name) known += (known.empty() ? "" : ", ") + gs.name;
  throw ModelError(
      impl_->srdf_path.string() + ": group '" + std::string(group_name) + "' has no group_state '" +
      std::string(state) + "' (states: " + (known.empty() ? "none" : known) +
      "); add <group_state name=\"" + std::string(state) + "\" group=\"" + std::string(group_name) +
      "\"> with a <joint name=\"...\" value=\"...\"/> for each of its joints");
}

bool RobotModel::collisionAllowed(int link_a, int link_b) const {
  return impl_->checked[impl_->pairIndex(link_a, link_b)] != 0;
}
std::size_t RobotModel::disabledPairCount() const {
  return impl_->disabled_pairs;
}
bool RobotModel::linksAdjacent(int link_a, int link_b) const {
  return impl_->adjacent[impl_->pairIndex(link_a, link_b)] != 0;
}

double RobotModel::Impl::jointValue(int joint, const Eigen::VectorXd& q) const {
  const RobotJoint& j = joints[static_cast<std::size_t>(joint)];
  if (j.first_variable >= 0) return q[j.first_variable];
  const ResolvedMimic& m = mimic[static_cast<std::size_t>(joint)];
  if (m.variable >= 0) return m.multiplier * q[m.variable] + m.offset;
  return 0.0;
}

Pose RobotModel::Impl::jointMotion(int joint, const Eigen::VectorXd& q) const {
  const RobotJoint& j = joints[static_cast<std::size_t>(joint)];
  Pose motion = Pose::Identity();
  switch (j.type) {
    case JointType::Fixed: break;
    case JointType::Revolute:
    case JointType::Continuous:
      motion.linear() = Eigen::AngleAxisd(jointValue(joint, q), j.axis).toRotationMatrix();
      break;
    case JointType::Prismatic: motion.translation() = jointValue(joint, q) * j.axis; break;
    case JointType::Planar: {
      const int v = j.first_variable;
      const Eigen::Matrix3d& frame = plane_frame[static_cast<std::size_t>(joint)];
      motion.translation() = frame * Eigen::Vector3d(q[v], q[v + 1], 0.0);
      motion.linear() = Eigen::AngleAxisd(q[v + 2], j.axis).toRotationMatrix();
      break;
    }
    case JointType::Floating: {
      const int v = j.first_variable;
      motion.translation() = Eigen::Vector3d(q[v], q[v + 1], q[v + 2]);
      Eigen::Quaterniond rotation(q[v + 6], q[v + 3], q[v + 4], q[v + 5]);
      if (rotation.norm() < 1e-12) rotation = Eigen::Quaterniond::Identity();
      motion.linear() = rotation.normalized().toRotationMatrix();
      break;
    }
  }
  return motion;
}

void RobotModel::forwardKinematics(const Eigen::VectorXd& q, std::vector<Pose>& link_poses) const {
  if (q.size() != variableCount())
    throw ModelError(impl_->urdf_path.string() + ": forwardKinematics needs " +
                     std::to_string(variableCount()) + " values, got " + std::to_string(q.size()));
  link_poses.resize(impl_->links.size());
  link_poses[0] = Pose::Identity();
  for (std::size_t j = 0; j < impl_->joints.size(); ++j) {
    const RobotJoint& joint = impl_->joints[j];
    const auto child = static_cast<std::size_t>(joint.child_link);
    link_poses[child] = link_poses[static_cast<std::size_t>(joint.parent_link)] * joint.origin *
                        impl_->jointMotion(static_cast<int>(j), q);
  }
}

Eigen::MatrixXd RobotModel::jacobian(const Eigen::VectorXd& q, int link,
                                     const Eigen::Vector3d& point_in_link) const {
  std::vector<Pose> poses;
  forwardKinematics(q, poses);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(6, variableCount());
  const Eigen::Vector3d point = poses[static_cast<std::size_t>(link)] * point_in_link;
  // Walk up from the link: every joint on the way moves the point.
  for (int l = link; impl_->links[static_cast<std::size_t>(l)].parent_joint >= 0;) {
    const int j = impl_->links[static_cast<std::size_t>(l)].parent_joint;
    const RobotJoint& joint = impl_->joints[static_cast<std::size_t>(j)];
    const Pose frame = poses[static_cast<std::size_t>(joint.parent_link)] * joint.origin;
    const Eigen::Vector3d axis = frame.linear() * joint.axis;
    const Eigen::Vector3d origin = frame.translation();
    int column = joint.first_variable;
    double scale = 1.0;
    if (column < 0 && impl_->mimic[static_cast<std::size_t>(j)].variable >= 0) {
      column = impl_->mimic[static_cast<std::size_t>(j)].variable;
      scale = impl_->mimic[static_cast<std::size_t>(j)].multiplier;
    }
    if (column >= 0) {
      switch (joint.type) {
        case JointType::Fixed: break;
        case JointType::Revolute:
        case JointType::Continuous:
          jac.block<3, 1>(0, column) += scale * axis.cross(point - origin);
          jac.block<3, 1>(3, column) += scale * axis;
          break;
        case JointType::Prismatic: jac.block<3, 1>(0, column) += scale * axis; break;
        case JointType::Planar: {
          const Eigen::Matrix3d plane =
              frame.linear() * impl_->plane_frame[static_cast<std::size_t>(j)];
          jac.block<3, 1>(0, column) += plane.col(0);
          jac.block<3, 1>(0, column + 1) += plane.col(1);
          // theta turns about the normal through the moved joint origin.
          const Eigen::Vector3d pivot =
              poses[static_cast<std::size_t>(joint.child_link)].translation();
          jac.block<3, 1>(0, column + 2) += axis.cross(point - pivot);
          jac.block<3, 1>(3, column + 2) += axis;
          break;
        }
        case JointType::Floating: {
          for (int k = 0; k < 3; ++k) jac.block<3, 1>(0, column + k) += frame.linear().col(k);
          // Angular velocity of a unit quaternion moving along component k (x, y, z, w):
          // omega = 2 * vec(dq * conj(q)), rotated into the world by the joint frame.
          const int v = column;
          Eigen::Quaterniond rot(q[v + 6], q[v + 3], q[v + 4], q[v + 5]);
          rot.normalize();
          const Eigen::Vector3d pivot =
              poses[static_cast<std::size_t>(joint.child_link)].translation();
          for (int k = 0; k < 4; ++k) {
            Eigen::Quaterniond dq(k == 3 ? 1.0 : 0.0, k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0,
                                  k == 2 ? 1.0 : 0.0);
            const Eigen::Vector3d omega = frame.linear() * (2.0 * (dq * rot.conjugate()).vec());
            jac.block<3, 1>(0, column + 3 + k) += omega.cross(point - pivot);
            jac.block<3, 1>(3, column + 3 + k) += omega;
          }
          break;
        }
      }
    }
    l = joint.parent_link;
  }
  return jac;
}

}  // namespace refinery
