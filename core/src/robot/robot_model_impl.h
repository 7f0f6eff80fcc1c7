#pragma once
// The data behind RobotModel, shared by the loader (which fills it) and the kinematics.

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "refinery/robot_model.h"
#include "refinery/srdf.h"

namespace refinery {

struct RobotModel::Impl {
  std::string name;
  std::filesystem::path urdf_path;
  std::filesystem::path srdf_path;
  SrdfDocument srdf;

  // Links in depth-first order from the root (index 0); joints in the order their child
  // links appear, so one forward pass over joints computes every link pose.
  std::vector<RobotLink> links;
  std::vector<RobotJoint> joints;
  std::unordered_map<std::string, int> link_index;
  std::unordered_map<std::string, int> joint_index;
  std::unordered_map<std::string, int> variable_index;

  std::vector<std::string> variable_names;
  std::vector<VariableLimits> limits;
  std::vector<int> variable_joint;
  /// Per joint: for mimic joints the variable it ultimately follows (chains of mimics are
  /// folded), with the folded multiplier and offset; joint = -1 otherwise.
  struct ResolvedMimic {
    int variable = -1;
    double multiplier = 1.0;
    double offset = 0.0;
  };
  std::vector<ResolvedMimic> mimic;
  /// Per planar joint: rotation taking the z axis onto the joint's normal.
  std::vector<Eigen::Matrix3d> plane_frame;

  std::vector<JointGroup> groups;
  std::vector<EndEffector> end_effectors;
  Eigen::VectorXd default_positions;

  std::vector<char> checked;   // links x links, row-major: 1 when a contact counts
  std::vector<char> adjacent;  // links x links
  std::size_t disabled_pairs = 0;

  std::size_t pairIndex(int a, int b) const {
    return static_cast<std::size_t>(a) * links.size() + static_cast<std::size_t>(b);
  }
  /// The value the joint moves by: its variable, or the mimicked one scaled.
  double jointValue(int joint, const Eigen::VectorXd& q) const;
  /// child-of-joint motion relative to the joint frame.
  Pose jointMotion(int joint, const Eigen::VectorXd& q) const;
};

class RobotModelBuilder {
 public:
  static std::shared_ptr<const RobotModel> make(std::unique_ptr<RobotModel::Impl> impl);
  /// The data behind a model, for the kinematics code of core (IK).
  static const RobotModel::Impl& impl(const RobotModel& model) { return *model.impl_; }
};

namespace detail {
/// Fills everything but the SRDF-derived parts from a parsed URDF (robot_loader.cpp).
std::unique_ptr<RobotModel::Impl> loadRobotImpl(const std::filesystem::path& urdf,
                                                const RobotLoadOptions& options);
/// Groups, end effectors, group states, default positions and the allowed-collision matrix
/// (srdf_apply.cpp). Also run without an SRDF (empty document) for adjacency and defaults.
void applySrdf(RobotModel::Impl& impl, SrdfDocument srdf, const RobotLoadOptions& options);
}  // namespace detail

}  // namespace refinery
