#include "manipulation/arm_reach.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "refinery/error.h"
#include "refinery/rng.h"

namespace refinery {

namespace {

// The search for how far the tool frame gets from the shoulder: random states of the chain,
// then random steps from the farthest, shrinking. Deterministic (a fixed seed).
constexpr int kSamples = 400;
constexpr int kSteps = 600;
constexpr std::uint64_t kSeed = 1;

/// The joints from the tool frame up to the chain's base, tool frame first.
std::vector<int> chainJoints(const RobotModel& model, const ArmInfo& arm) {
  std::vector<int> chain;
  const int base = model.linkIndex(model.group(arm.group).base_link);
  for (int link = model.linkIndex(arm.tip_link); link >= 0 && link != base;) {
    const int joint = model.links()[static_cast<std::size_t>(link)].parent_joint;
    if (joint < 0) break;
    chain.push_back(joint);
    link = model.joints()[static_cast<std::size_t>(joint)].parent_link;
  }
  return chain;
}

struct Stretch {
  RobotState state;
  std::vector<int> variables;  ///< the chain's
  int shoulder_link = -1;
  int tip_link = -1;

  double distance(const Eigen::VectorXd& values) {
    for (std::size_t i = 0; i < variables.size(); ++i)
      state.setPosition(variables[i], values[static_cast<Eigen::Index>(i)]);
    return (state.linkPose(tip_link).translation() - state.linkPose(shoulder_link).translation())
        .norm();
  }
};

/// The farthest the tool frame gets from the shoulder, found by sampling; `bound` (the
/// offsets added up) when some state reaches it, as a chain whose offsets line up does.
double farthestReach(Stretch stretch, double bound) {
  const auto& limits = stretch.state.model().variableLimits();
  const auto n = static_cast<Eigen::Index>(stretch.variables.size());
  Eigen::VectorXd lower(n), upper(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const VariableLimits& l = limits[static_cast<std::size_t>(stretch.variables[i])];
    lower[i] = l.lower;
    upper[i] = l.upper;
  }
  // All zero (clamped) first: the PR2's arm is straight there, and so its offsets' sum.
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n).cwiseMax(lower).cwiseMin(upper);
  double farthest = stretch.distance(best);
  Rng rng(kSeed);
  for (int k = 0; k < kSamples && farthest < bound - 1e-6; ++k) {
    Eigen::VectorXd q(n);
    for (Eigen::Index i = 0; i < n; ++i) q[i] = rng.uniform(lower[i], upper[i]);
    const double d = stretch.distance(q);
    if (d > farthest) std::tie(farthest, best) = std::make_pair(d, q);
  }
  for (int k = 0; k < kSteps && farthest < bound - 1e-6; ++k) {
    const double step = 0.5 * std::pow(0.01, static_cast<double>(k) / kSteps);
    Eigen::VectorXd q = best;
    for (Eigen::Index i = 0; i < n; ++i) q[i] += rng.uniform(-step, step);
    q = q.cwiseMax(lower).cwiseMin(upper);
    const double d = stretch.distance(q);
    if (d > farthest) std::tie(farthest, best) = std::make_pair(d, q);
  }
  return farthest >= bound - 1e-6 ? bound : farthest;
}

}  // namespace

ArmReach armReach(const RobotState& state, const ArmInfo& arm) {
  const RobotModel& model = state.model();
  const std::vector<RobotJoint>& joints = model.joints();
  const std::vector<int> chain = chainJoints(model, arm);
  // The shoulder is the moving joint nearest the base; the arm is everything after it.
  int shoulder = -1;
  for (int joint : chain) {
    if (joints[static_cast<std::size_t>(joint)].type != JointType::Fixed) shoulder = joint;
  }
  if (shoulder < 0) throw Error("arm '" + arm.name + "': its chain has no moving joint");
  ArmReach reach;
  const int shoulder_link = joints[static_cast<std::size_t>(shoulder)].child_link;
  reach.shoulder = state.linkPose(shoulder_link).translation();
  double offsets = 0.0;  // an upper bound: the offsets added up
  Stretch stretch{state, {}, shoulder_link, model.linkIndex(arm.tip_link)};
  for (int joint : chain) {
    const RobotJoint& j = joints[static_cast<std::size_t>(joint)];
    for (int v = 0; v < j.variable_count && j.first_variable >= 0; ++v)
      stretch.variables.push_back(j.first_variable + v);
    if (joint == shoulder) break;
    offsets += j.origin.translation().norm();
  }
  reach.length = farthestReach(std::move(stretch), offsets);
  return reach;
}

double reachAhead(const std::vector<ArmReach>& reaches, double height, double fraction) {
  if (reaches.empty()) return 0.0;
  double length = reaches.front().length;
  double rear = reaches.front().shoulder.x();
  double drop = 0.0;
  for (const ArmReach& r : reaches) {
    length = std::min(length, r.length);
    rear = std::min(rear, r.shoulder.x());
    drop = std::max(drop, std::abs(r.shoulder.z() - height));
  }
  const double radius = fraction * length;
  if (radius <= drop) return 0.0;
  return rear + std::sqrt(radius * radius - drop * drop);
}

}  // namespace refinery
