#pragma once
// BatchKinematics: forward kinematics of the links a set of variables moves, for a SIMD
// batch of states at once (one state per float lane, xsimd). The sphere world checks the
// states along a motion this way: what differs between them is only the group's joints
// and the links below them, and a chain of 3x3 products in float lanes costs about what
// one state's costs in double (docs/collision.md, "Many states at once").
//
// Fixed, revolute, continuous and prismatic joints (and mimics of them) move in lanes; a
// planar or floating joint among the moved ones makes the set unsupported (the world
// then checks one state at a time). Float rounding moves a link of a chain about a metre
// long by well under 1e-6 m against RobotModel::forwardKinematics.

#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"
#include "refinery/robot_model.h"
#include "sphere_simd.h"

namespace refinery::detail {

/// A link's pose in every lane: rotation rows r[0..8] (row major) and translation t.
struct LanePose {
  FloatBatch r[9];
  FloatBatch t[3];
  /// The point `p` (in the link frame) in the world, in each lane.
  void apply(float px, float py, float pz, FloatBatch& x, FloatBatch& y, FloatBatch& z) const {
    x = xsimd::fma(r[0], FloatBatch(px),
                   xsimd::fma(r[1], FloatBatch(py), xsimd::fma(r[2], FloatBatch(pz), t[0])));
    y = xsimd::fma(r[3], FloatBatch(px),
                   xsimd::fma(r[4], FloatBatch(py), xsimd::fma(r[5], FloatBatch(pz), t[1])));
    z = xsimd::fma(r[6], FloatBatch(px),
                   xsimd::fma(r[7], FloatBatch(py), xsimd::fma(r[8], FloatBatch(pz), t[2])));
  }
};

class BatchKinematics {
 public:
  /// The joints `variables` (indices into the robot's variables) move, directly or as
  /// their mimics, and every joint below them.
  BatchKinematics(const RobotModel& model, const std::vector<int>& variables);

  bool supported() const { return supported_; }
  /// Whether `link` moves with the variables.
  bool moves(int link) const { return moved_[static_cast<std::size_t>(link)]; }

  /// The pose of every moved link in each lane, into `out` (indexed by link; other links'
  /// entries are left alone). `lanes[i]`: the values of variables[i]; `poses`: the links'
  /// poses (RobotModel::forwardKinematics) and `q` the values of a state with the same
  /// values of every other variable.
  void compute(const std::vector<FloatBatch>& lanes, const std::vector<Pose>& poses,
               const Eigen::VectorXd& q, std::vector<LanePose>& out) const;

 private:
  /// Where a moved joint's value comes from: a lane of the batch, or the state's `q`.
  struct MovedJoint {
    JointType type = JointType::Fixed;
    int parent_link = -1, child_link = -1;
    bool parent_moves = false;
    float origin_r[9] = {}, origin_t[3] = {}, axis[3] = {};
    int lane_variable = -1;   ///< index into `variables` when the value is in the lanes
    int state_variable = -1;  ///< else the robot variable it reads from `q` (-1: none)
    float multiplier = 1.0f;  ///< a mimic's value: multiplier * source + offset
    float offset = 0.0f;
  };

  std::vector<MovedJoint> joints_;  ///< in the model's order (parents before children)
  std::vector<bool> moved_;         ///< per link
  bool supported_ = true;
};

}  // namespace refinery::detail
