#pragma once
/// @file
/// RobotModel: the immutable kinematic and collision model of a robot, read from URDF
/// (urdfdom) with meshes (assimp) and an optional SRDF (groups, end effectors, disabled
/// collision pairs). Variables are the robot's degrees of freedom in a fixed order;
/// a RobotState holds their values.

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery {

enum class JointType { Fixed, Revolute, Continuous, Prismatic, Planar, Floating };

struct RobotLink {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root link
  std::vector<int> child_joints;
  std::vector<PlacedShape> collision;  ///< in the link's frame
};

struct MimicSpec {
  int joint = -1;  ///< the joint it copies
  double multiplier = 1.0;
  double offset = 0.0;
};

struct RobotJoint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Pose origin = Pose::Identity();  ///< parent_link_T_joint at zero position
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  int first_variable = -1;  ///< index of its first variable; -1 for fixed and mimic joints
  int variable_count = 0;   ///< 1 for revolute/prismatic/continuous, 3 planar, 7 floating
  std::optional<MimicSpec> mimic;
};

/// Limits of one variable. Continuous joints are unbounded (bounded = false); lower and
/// upper then hold [-pi, pi], the range to sample them from. Planar and floating
/// translations are unbounded with infinite lower/upper; quaternion components lie in
/// [-1, 1].
struct VariableLimits {
  double lower = 0.0;
  double upper = 0.0;
  bool bounded = true;
  /// The URDF's `<limit velocity=...>` (m/s or rad/s); +inf where the URDF gives none or 0
  /// (planar and floating joints, limits without a velocity). Trajectory timing fills the
  /// gaps from the run config's `timing:` (time_parameterization.h).
  double max_velocity = std::numeric_limits<double>::infinity();
};

/// A named set of variables (an SRDF group): an arm as a chain, or the planar base.
struct JointGroup {
  std::string name;
  std::vector<int> variables;  ///< indices into the robot's variables, in chain order
  std::string base_link;       ///< chain groups: the link the chain starts at
  std::string tip_link;        ///< chain groups: the link the chain ends at ("" otherwise)
};

/// An SRDF end_effector: the gripper attached to a group's tip.
struct EndEffector {
  std::string name;
  std::string parent_link;
  std::string parent_group;
  std::string group;  ///< the gripper's own group
};

struct RobotLoadOptions {
  /// SRDF to read; when empty, "<urdf stem>.srdf" beside the URDF is used if present.
  std::filesystem::path srdf;
  /// Extra folders in which package:// and relative mesh URIs are resolved.
  std::vector<std::filesystem::path> mesh_search_path;
  /// Skip loading meshes (faster; collision meshes then become empty bodies).
  bool load_meshes = true;
  /// Apply the SRDF's disable_collisions. Off when generating them anew, so that a
  /// collision world built for the model reports every non-adjacent pair.
  bool use_srdf_disabled_collisions = true;
};

struct SrdfDocument;

class RobotModel {
 public:
  /// Reads a URDF and its SRDF. Throws ModelError naming the file and element at fault.
  static std::shared_ptr<const RobotModel> load(const std::filesystem::path& urdf,
                                                const RobotLoadOptions& options = {});

  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;
  ~RobotModel();

  const std::string& name() const;
  const std::filesystem::path& urdfPath() const;
  /// The SRDF that was applied; empty when there was none.
  const std::filesystem::path& srdfPath() const;
  /// That SRDF's contents (an empty document when there was none).
  const SrdfDocument& srdf() const;
  const std::vector<RobotLink>& links() const;
  const std::vector<RobotJoint>& joints() const;
  int rootLink() const;
  /// -1 when there is no such link / joint / variable.
  int linkIndex(std::string_view name) const;
  int jointIndex(std::string_view name) const;
  int variableIndex(std::string_view name) const;

  int variableCount() const;
  const std::vector<std::string>& variableNames() const;
  const std::vector<VariableLimits>& variableLimits() const;
  /// The joint that owns a variable.
  int variableJoint(int variable) const;
  /// Zero, clamped into the limits; or the SRDF group_state named "default" if any.
  Eigen::VectorXd defaultPositions() const;

  const std::vector<JointGroup>& groups() const;
  /// Throws ModelError listing the known groups when there is none by that name.
  const JointGroup& group(std::string_view name) const;
  bool hasGroup(std::string_view name) const;
  const std::vector<EndEffector>& endEffectors() const;
  /// SRDF group_state values, by variable name; throws ModelError when unknown.
  std::vector<std::pair<std::string, double>> groupState(std::string_view group,
                                                         std::string_view state) const;

  /// False for pairs disabled in the SRDF, adjacent links, and a link with itself: true
  /// means a contact between the two links counts (the pair must be checked).
  bool collisionAllowed(int link_a, int link_b) const;
  /// Number of distinct link pairs the SRDF's disable_collisions names.
  std::size_t disabledPairCount() const;
  /// True for links joined by a joint, or joined through links without collision geometry
  /// or through fixed joints (MoveIt's setup assistant's "Adjacent" pairs).
  bool linksAdjacent(int link_a, int link_b) const;

  /// World pose of every link for variable values `q` (size variableCount()).
  void forwardKinematics(const Eigen::VectorXd& q, std::vector<Pose>& link_poses) const;
  /// 6 x variableCount() geometric Jacobian of `link` at point `point_in_link`: rows are
  /// linear velocity then angular velocity, in the world frame.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q, int link,
                           const Eigen::Vector3d& point_in_link = Eigen::Vector3d::Zero()) const;

  struct Impl;

 private:
  explicit RobotModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  friend class RobotModelBuilder;
};

}  // namespace refinery
