#include "batch_kinematics.h"

#include <algorithm>

namespace refinery::detail {

namespace {

/// The robot variable a joint's value follows, and how (value = multiplier * q[v] + offset);
/// -1 for a joint without one (fixed).
int sourceVariable(const std::vector<RobotJoint>& joints, int joint, double& multiplier,
                   double& offset) {
  multiplier = 1.0;
  offset = 0.0;
  // A mimic of a mimic composes; a cycle is refused by the model's loader already, the
  // bound only keeps this loop finite whatever it is given.
  for (std::size_t depth = 0; depth <= joints.size(); ++depth) {
    const RobotJoint& j = joints[static_cast<std::size_t>(joint)];
    if (j.first_variable >= 0) return j.first_variable;
    if (!j.mimic || j.mimic->joint < 0) return -1;
    offset = multiplier * j.mimic->offset + offset;
    multiplier *= j.mimic->multiplier;
    joint = j.mimic->joint;
  }
  return -1;
}

void toFloats(const Pose& pose, float r[9], float t[3]) {
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) r[3 * i + k] = static_cast<float>(pose.linear()(i, k));
    t[i] = static_cast<float>(pose.translation()[i]);
  }
}

/// `pose` broadcast to every lane.
LanePose broadcast(const Pose& pose) {
  float r[9], t[3];
  toFloats(pose, r, t);
  LanePose out;
  for (int i = 0; i < 9; ++i) out.r[i] = FloatBatch(r[i]);
  for (int i = 0; i < 3; ++i) out.t[i] = FloatBatch(t[i]);
  return out;
}

}  // namespace

BatchKinematics::BatchKinematics(const RobotModel& model, const std::vector<int>& variables)
    : moved_(model.links().size(), false) {
  const auto& joints = model.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const RobotJoint& joint = joints[j];
    MovedJoint moved;
    double multiplier = 1.0, offset = 0.0;
    const int source = sourceVariable(joints, static_cast<int>(j), multiplier, offset);
    const auto lane = std::find(variables.begin(), variables.end(), source);
    moved.parent_moves = moved_[static_cast<std::size_t>(joint.parent_link)];
    const bool in_lanes = source >= 0 && lane != variables.end();
    if (!in_lanes && !moved.parent_moves) continue;
    if (joint.type == JointType::Planar || joint.type == JointType::Floating) {
      supported_ = false;
      return;
    }
    moved.type = joint.type;
    moved.parent_link = joint.parent_link;
    moved.child_link = joint.child_link;
    toFloats(joint.origin, moved.origin_r, moved.origin_t);
    for (int i = 0; i < 3; ++i) moved.axis[i] = static_cast<float>(joint.axis[i]);
    if (in_lanes)
      moved.lane_variable = static_cast<int>(lane - variables.begin());
    else
      moved.state_variable = source;
    moved.multiplier = static_cast<float>(multiplier);
    moved.offset = static_cast<float>(offset);
    moved_[static_cast<std::size_t>(joint.child_link)] = true;
    joints_.push_back(moved);
  }
}

void BatchKinematics::compute(const std::vector<FloatBatch>& lanes, const std::vector<Pose>& poses,
                              const Eigen::VectorXd& q, std::vector<LanePose>& out) const {
  out.resize(moved_.size());
  for (const MovedJoint& j : joints_) {
    const LanePose parent = j.parent_moves
                                ? out[static_cast<std::size_t>(j.parent_link)]
                                : broadcast(poses[static_cast<std::size_t>(j.parent_link)]);
    // parent * origin: the joint frame before its motion.
    LanePose frame;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        frame.r[3 * i + k] =
            xsimd::fma(parent.r[3 * i], FloatBatch(j.origin_r[k]),
                       xsimd::fma(parent.r[3 * i + 1], FloatBatch(j.origin_r[3 + k]),
                                  parent.r[3 * i + 2] * FloatBatch(j.origin_r[6 + k])));
      }
      frame.t[i] = xsimd::fma(
          parent.r[3 * i], FloatBatch(j.origin_t[0]),
          xsimd::fma(parent.r[3 * i + 1], FloatBatch(j.origin_t[1]),
                     xsimd::fma(parent.r[3 * i + 2], FloatBatch(j.origin_t[2]), parent.t[i])));
    }
    LanePose& child = out[static_cast<std::size_t>(j.child_link)];
    if (j.type == JointType::Fixed) {
      child = frame;
      continue;
    }
    FloatBatch value(0.0f);
    if (j.lane_variable >= 0)
      value = lanes[static_cast<std::size_t>(j.lane_variable)];
    else if (j.state_variable >= 0)
      value = FloatBatch(static_cast<float>(q[j.state_variable]));
    value = xsimd::fma(value, FloatBatch(j.multiplier), FloatBatch(j.offset));
    const FloatBatch ax(j.axis[0]), ay(j.axis[1]), az(j.axis[2]);
    if (j.type == JointType::Prismatic) {
      child = frame;
      const FloatBatch dx = ax * value, dy = ay * value, dz = az * value;
      for (int i = 0; i < 3; ++i)
        child.t[i] = xsimd::fma(
            frame.r[3 * i], dx,
            xsimd::fma(frame.r[3 * i + 1], dy, xsimd::fma(frame.r[3 * i + 2], dz, frame.t[i])));
      continue;
    }
    // Revolute or continuous: frame * rotation about the axis (Rodrigues' formula).
    const auto [s, c] = xsimd::sincos(value);
    const FloatBatch v = FloatBatch(1.0f) - c;
    const FloatBatch m[9] = {xsimd::fma(v * ax, ax, c),      xsimd::fms(v * ax, ay, s * az),
                             xsimd::fma(v * ax, az, s * ay), xsimd::fma(v * ay, ax, s * az),
                             xsimd::fma(v * ay, ay, c),      xsimd::fms(v * ay, az, s * ax),
                             xsimd::fms(v * az, ax, s * ay), xsimd::fma(v * az, ay, s * ax),
                             xsimd::fma(v * az, az, c)};
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k)
        child.r[3 * i + k] =
            xsimd::fma(frame.r[3 * i], m[k],
                       xsimd::fma(frame.r[3 * i + 1], m[3 + k], frame.r[3 * i + 2] * m[6 + k]));
      child.t[i] = frame.t[i];
    }
  }
}

}  // namespace refinery::detail
