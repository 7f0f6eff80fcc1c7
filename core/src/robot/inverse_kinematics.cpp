// Damped least squares IK on the joints between the robot's root and the tip link.
#include "refinery/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "refinery/error.h"
#include "refinery/rng.h"
#include "robot_model_impl.h"

namespace refinery {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct ChainJoint {
  int joint = -1;
  int column = -1;     // the group variable (index into group.variables) it moves, or -1
  double scale = 1.0;  // mimic multiplier
};

}  // namespace

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::Solved: return "solved";
    case IkStatus::NotSolved: return "not solved";
    case IkStatus::Timeout: return "timeout";
  }
  return "unknown";
}

struct IkSolver::Impl {
  std::shared_ptr<const RobotModel> model;
  const RobotModel::Impl* data = nullptr;
  IkOptions options;
  std::vector<int> variables;  // the group's, as robot variable indices
  std::vector<VariableLimits> limits;
  std::vector<ChainJoint> chain;  // root to tip
  int tip = -1;

  struct Frame {
    Eigen::Vector3d origin;
    Eigen::Vector3d axis;
  };

  // Tip pose, and the world frame of every chain joint for the Jacobian.
  Pose forward(const Eigen::VectorXd& q, std::vector<Frame>* frames) const {
    Pose t = Pose::Identity();
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const RobotJoint& joint = data->joints[static_cast<std::size_t>(chain[k].joint)];
      t = t * joint.origin;
      if (frames != nullptr) (*frames)[k] = {t.translation(), t.linear() * joint.axis};
      if (joint.type != JointType::Fixed) t = t * data->jointMotion(chain[k].joint, q);
    }
    return t * options.tip_offset;
  }

  // Position error (target - current) and orientation error as a rotation vector.
  Eigen::Matrix<double, 6, 1> error(const Pose& target, const Pose& current) const {
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.translation() - current.translation();
    if (options.orientation) {
      const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
      e.tail<3>() = aa.axis() * aa.angle();
    } else {
      e.tail<3>().setZero();
    }
    return e;
  }

  void clampInto(Eigen::VectorXd& q) const {
    for (std::size_t i = 0; i < variables.size(); ++i) {
      double& v = q[variables[i]];
      const VariableLimits& l = limits[i];
      if (l.bounded) {
        v = std::clamp(v, l.lower, l.upper);
      } else if (std::isfinite(l.lower) && l.upper - l.lower <= 2 * kPi + 1e-9) {
        v = std::remainder(v, 2 * kPi);  // continuous angles stay in [-pi, pi]
      }
    }
  }

  void randomize(Eigen::VectorXd& q, Rng& rng) const {
    for (std::size_t i = 0; i < variables.size(); ++i) {
      const VariableLimits& l = limits[i];
      if (std::isfinite(l.lower) && std::isfinite(l.upper))
        q[variables[i]] = rng.uniform(l.lower, l.upper);
    }
  }
};

IkSolver::IkSolver(std::shared_ptr<const RobotModel> model, const std::string& group_name,
                   IkOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.model = std::move(model);
  s.data = &RobotModelBuilder::impl(*s.model);
  s.options = std::move(options);
  const JointGroup& group = s.model->group(group_name);
  const std::string tip_name = s.options.tip_link.empty() ? group.tip_link : s.options.tip_link;
  const std::string where = s.model->urdfPath().string() + ": IK for group '" + group_name + "'";
  if (tip_name.empty())
    throw ModelError(where + ": the group is not a chain; name the tip link (IkOptions::tip_link)");
  s.tip = s.model->linkIndex(tip_name);
  if (s.tip < 0) throw ModelError(where + ": tip link '" + tip_name + "' is not a link");
  if (group.variables.empty()) throw ModelError(where + ": the group has no variables");
  s.variables = group.variables;
  for (int v : s.variables)
    s.limits.push_back(s.model->variableLimits()[static_cast<std::size_t>(v)]);

  std::vector<int> path;
  for (int l = s.tip; s.data->links[static_cast<std::size_t>(l)].parent_joint >= 0;) {
    const int j = s.data->links[static_cast<std::size_t>(l)].parent_joint;
    path.push_back(j);
    l = s.data->joints[static_cast<std::size_t>(j)].parent_link;
  }
  bool moves = false;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    ChainJoint c;
    c.joint = *it;
    const RobotJoint& joint = s.data->joints[static_cast<std::size_t>(c.joint)];
    int variable = joint.first_variable;
    if (variable < 0 && s.data->mimic[static_cast<std::size_t>(c.joint)].variable >= 0) {
      variable = s.data->mimic[static_cast<std::size_t>(c.joint)].variable;
      c.scale = s.data->mimic[static_cast<std::size_t>(c.joint)].multiplier;
    }
    const auto found = std::find(s.variables.begin(), s.variables.end(), variable);
    if (variable >= 0 && found != s.variables.end()) {
      if (joint.type == JointType::Planar || joint.type == JointType::Floating)
        throw ModelError(where + ": joint '" + joint.name +
                         "' is planar or floating; IK supports revolute, continuous and "
                         "prismatic joints");
      c.column = static_cast<int>(found - s.variables.begin());
      moves = true;
    }
    s.chain.push_back(c);
  }
  if (!moves) throw ModelError(where + ": none of its variables moves tip link '" + tip_name + "'");
}

IkSolver::~IkSolver() = default;
IkSolver::IkSolver(IkSolver&&) noexcept = default;
IkSolver& IkSolver::operator=(IkSolver&&) noexcept = default;

const IkOptions& IkSolver::options() const {
  return impl_->options;
}
const RobotModel& IkSolver::model() const {
  return *impl_->model;
}
Pose IkSolver::tipPose(const Eigen::VectorXd& positions) const {
  return impl_->forward(positions, nullptr);
}

IkResult IkSolver::solve(const Pose& target, const Eigen::VectorXd& seed, Rng& rng,
                         Deadline deadline) const {
  const Impl& s = *impl_;
  if (seed.size() != s.model->variableCount())
    throw ModelError(s.model->urdfPath().string() + ": IK seed needs " +
                     std::to_string(s.model->variableCount()) + " values, got " +
                     std::to_string(seed.size()));
  const int m = static_cast<int>(s.variables.size());
  const double tol_p = s.options.position_tolerance;
  const double tol_r = s.options.orientation ? s.options.orientation_tolerance : INFINITY;
  // Weigh orientation so that one tolerance unit costs the same as the other.
  const double w_r = s.options.orientation ? tol_p / s.options.orientation_tolerance : 0.0;
  auto cost = [&](const Eigen::Matrix<double, 6, 1>& e) {
    return e.head<3>().squaredNorm() + w_r * w_r * e.tail<3>().squaredNorm();
  };

  IkResult result;
  result.positions = seed;
  double best_cost = INFINITY;
  std::vector<Impl::Frame> frames(s.chain.size());
  std::vector<Impl::Frame> trial_frames(s.chain.size());
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac(6, m);
  Eigen::VectorXd q = seed;
  Eigen::VectorXd trial = seed;

  // The best configuration seen so far is what an unsolved call returns.
  auto keepBest = [&](const Eigen::VectorXd& at, const Eigen::Matrix<double, 6, 1>& err,
                      double at_cost) {
    best_cost = at_cost;
    result.positions = at;
    result.position_error = err.head<3>().norm();
    result.orientation_error = err.tail<3>().norm();
  };
  for (int attempt = 0; attempt < s.options.max_attempts; ++attempt) {
    ++result.attempts;
    if (attempt > 0) s.randomize(q, rng);
    s.clampInto(q);
    Pose tip = s.forward(q, &frames);
    Eigen::Matrix<double, 6, 1> e = s.error(target, tip);
    double c = cost(e);
    double lambda = 1e-3;
    for (int it = 0; it < s.options.max_iterations; ++it) {
      if (c < best_cost) keepBest(q, e, c);
      if (e.head<3>().norm() <= tol_p && e.tail<3>().norm() <= tol_r) {
        result.status = IkStatus::Solved;
        return result;
      }
      if (deadline.expired()) {
        result.status = IkStatus::Timeout;
        return result;
      }
      ++result.iterations;
      jac.setZero();
      for (std::size_t k = 0; k < s.chain.size(); ++k) {
        const ChainJoint& cj = s.chain[k];
        if (cj.column < 0) continue;
        const RobotJoint& joint = s.data->joints[static_cast<std::size_t>(cj.joint)];
        const Impl::Frame& f = frames[k];
        if (joint.type == JointType::Prismatic) {
          jac.block<3, 1>(0, cj.column) += cj.scale * f.axis;
        } else {
          jac.block<3, 1>(0, cj.column) += cj.scale * f.axis.cross(tip.translation() - f.origin);
          jac.block<3, 1>(3, cj.column) += cj.scale * f.axis;
        }
      }
      jac.bottomRows<3>() *= w_r;
      Eigen::Matrix<double, 6, 1> ew = e;
      ew.tail<3>() *= w_r;
      // Levenberg-Marquardt: grow the damping until a step lowers the error.
      const Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose();
      bool improved = false;
      for (int tries = 0; tries < 8 && !improved; ++tries) {
        const Eigen::Matrix<double, 6, 6> a =
            jjt + lambda * Eigen::Matrix<double, 6, 6>::Identity();
        Eigen::VectorXd dq = jac.transpose() * a.ldlt().solve(ew);
        const double largest = dq.cwiseAbs().maxCoeff();
        if (largest > s.options.max_step) dq *= s.options.max_step / largest;
        trial = q;
        for (int i = 0; i < m; ++i) trial[s.variables[static_cast<std::size_t>(i)]] += dq[i];
        s.clampInto(trial);
        const Pose trial_tip = s.forward(trial, &trial_frames);
        const Eigen::Matrix<double, 6, 1> trial_e = s.error(target, trial_tip);
        const double trial_c = cost(trial_e);
        if (trial_c < c) {
          q.swap(trial);
          frames.swap(trial_frames);
          tip = trial_tip;
          e = trial_e;
          c = trial_c;
          lambda = std::max(lambda * 0.3, 1e-9);
          improved = true;
        } else {
          lambda *= 10.0;
        }
      }
      if (!improved) break;  // stuck (a limit or a singularity): restart elsewhere
    }
    if (c < best_cost) {
      keepBest(q, e, c);
      if (e.head<3>().norm() <= tol_p && e.tail<3>().norm() <= tol_r) {
        result.status = IkStatus::Solved;
        return result;
      }
    }
  }
  result.status = IkStatus::NotSolved;
  return result;
}

}  // namespace refinery
