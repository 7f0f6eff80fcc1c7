#include "group_space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "angles.h"
#include "refinery/error.h"

namespace refinery::detail {

namespace {

namespace ob = ompl::base;

// OMPL's default samplers, reseeded locally (their rng_ is protected). Seeding each sampler
// instead of calling the process-global ompl::RNG::setSeed keeps runs reproducible without
// touching state that other users of OMPL in the process may rely on.
class SeededRealVectorSampler final : public ob::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};
class SeededSO2Sampler final : public ob::SO2StateSampler {
 public:
  SeededSO2Sampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::SO2StateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

std::uint_fast32_t nextSeed(Rng& rng) {
  // OMPL seeds a 32-bit Mersenne twister; 0 is avoided because OMPL treats it as "unset".
  const auto seed = static_cast<std::uint_fast32_t>(rng.next() & 0xffffffffULL);
  return seed == 0 ? 1 : seed;
}

void seedRealVector(ob::StateSpace& space, const std::shared_ptr<Rng>& seeds) {
  space.setStateSamplerAllocator([seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededRealVectorSampler>(s, nextSeed(*seeds));
  });
}
void seedSO2(ob::StateSpace& space, const std::shared_ptr<Rng>& seeds) {
  space.setStateSamplerAllocator([seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSO2Sampler>(s, nextSeed(*seeds));
  });
}

// Which joint a variable belongs to, and its offset within the joint.
struct VariableOwner {
  int joint = -1;
  int offset = 0;
};

std::vector<VariableOwner> variableOwners(const RobotModel& model) {
  std::vector<VariableOwner> owners(static_cast<std::size_t>(model.variableCount()));
  const auto& joints = model.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    for (int k = 0; k < joints[j].variable_count && joints[j].first_variable >= 0; ++k)
      owners[static_cast<std::size_t>(joints[j].first_variable + k)] = {static_cast<int>(j), k};
  }
  return owners;
}

// The group positions (0, 1, 2) of x, y and theta when the group is a planar base.
std::optional<std::array<int, 3>> planarLayout(const RobotModel& model, const JointGroup& group) {
  if (group.variables.size() != 3) return std::nullopt;
  const auto owners = variableOwners(model);
  const auto& joints = model.joints();
  const auto owner = [&](int i) { return owners[static_cast<std::size_t>(group.variables[i])]; };
  const auto joint = [&](int i) -> const RobotJoint& {
    return joints[static_cast<std::size_t>(owner(i).joint)];
  };
  for (int i = 0; i < 3; ++i)
    if (owner(i).joint < 0) return std::nullopt;

  std::array<int, 3> layout{-1, -1, -1};
  if (owner(0).joint == owner(1).joint && owner(1).joint == owner(2).joint &&
      joint(0).type == JointType::Planar) {
    for (int i = 0; i < 3; ++i) layout[static_cast<std::size_t>(owner(i).offset)] = i;
    return layout;
  }
  std::vector<int> prismatic;
  int angle = -1;
  for (int i = 0; i < 3; ++i) {
    if (joint(i).type == JointType::Prismatic) prismatic.push_back(i);
    if (joint(i).type == JointType::Continuous) angle = i;
  }
  if (prismatic.size() != 2 || angle < 0) return std::nullopt;
  // x is the prismatic joint whose axis is closer to the x axis.
  const bool first_is_x =
      std::abs(joint(prismatic[0]).axis.x()) >= std::abs(joint(prismatic[1]).axis.x());
  layout[0] = first_is_x ? prismatic[0] : prismatic[1];
  layout[1] = first_is_x ? prismatic[1] : prismatic[0];
  layout[2] = angle;
  return layout;
}

bool isAngular(const RobotModel& model, const std::vector<VariableOwner>& owners, int variable) {
  const VariableOwner& o = owners[static_cast<std::size_t>(variable)];
  if (o.joint < 0) return false;
  const RobotJoint& j = model.joints()[static_cast<std::size_t>(o.joint)];
  return j.type == JointType::Continuous || (j.type == JointType::Planar && o.offset == 2);
}

// An interval that contains start and goal with `margin` around them.
std::pair<double, double> boxAround(double start, double goal, double margin) {
  double lo = std::min(start, goal) - margin;
  double hi = std::max(start, goal) + margin;
  if (!(hi > lo)) hi = lo + 1e-6;  // OMPL needs lower < upper
  return {lo, hi};
}

}  // namespace

GroupSpace::GroupSpace(const RobotModel& model, const JointGroup& group,
                       const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                       const OmplSettings& settings, std::shared_ptr<Rng> sampler_seeds) {
  const std::size_t n = group.variables.size();
  const auto owners = variableOwners(model);
  const auto& limits = model.variableLimits();
  names_.resize(n);
  angular_.assign(n, false);
  lower_.assign(n, -std::numeric_limits<double>::infinity());
  upper_.assign(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const int v = group.variables[i];
    names_[i] = model.variableNames()[static_cast<std::size_t>(v)];
    angular_[i] = isAngular(model, owners, v);
    if (angular_[i]) continue;
    const VariableLimits& lim = limits[static_cast<std::size_t>(v)];
    if (lim.bounded) {
      lower_[i] = lim.lower;
      upper_[i] = lim.upper;
    } else {
      std::tie(lower_[i], upper_[i]) =
          boxAround(start[static_cast<Eigen::Index>(i)], goal[static_cast<Eigen::Index>(i)],
                    settings.base_margin);
    }
  }

  if (const auto layout = planarLayout(model, group)) {
    planar_base_ = true;
    const int ix = (*layout)[0], iy = (*layout)[1];
    if (settings.base_bounds) {
      const auto& b = *settings.base_bounds;
      // The configured box, cut to the joints' own limits where they have any.
      const auto cut = [&](int i, double lo, double hi) {
        const VariableLimits& lim =
            limits[static_cast<std::size_t>(group.variables[static_cast<std::size_t>(i)])];
        lower_[static_cast<std::size_t>(i)] = lim.bounded ? std::max(lo, lim.lower) : lo;
        upper_[static_cast<std::size_t>(i)] = lim.bounded ? std::min(hi, lim.upper) : hi;
      };
      cut(ix, b[0], b[1]);
      cut(iy, b[2], b[3]);
      if (!(upper_[static_cast<std::size_t>(ix)] > lower_[static_cast<std::size_t>(ix)]) ||
          !(upper_[static_cast<std::size_t>(iy)] > lower_[static_cast<std::size_t>(iy)])) {
        throw ConfigError("ompl: base_bounds do not overlap the limits of group '" + group.name +
                          "'");
      }
    }
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, lower_[static_cast<std::size_t>(ix)]);
    bounds.setHigh(0, upper_[static_cast<std::size_t>(ix)]);
    bounds.setLow(1, lower_[static_cast<std::size_t>(iy)]);
    bounds.setHigh(1, upper_[static_cast<std::size_t>(iy)]);
    se2->setBounds(bounds);
    seedRealVector(*se2->getSubspace(0), sampler_seeds);
    seedSO2(*se2->getSubspace(1), sampler_seeds);
    space_ = se2;
    real_to_group_ = {(*layout)[0], (*layout)[1], (*layout)[2]};
    description_ = "SE2(x=" + names_[static_cast<std::size_t>(ix)] +
                   ", y=" + names_[static_cast<std::size_t>(iy)] +
                   ", theta=" + names_[static_cast<std::size_t>((*layout)[2])] + ")";
    return;
  }

  std::vector<int> linear, angles;
  for (std::size_t i = 0; i < n; ++i)
    (angular_[i] ? angles : linear).push_back(static_cast<int>(i));
  ob::StateSpacePtr vector_space;
  if (!linear.empty()) {
    auto rv = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(linear.size()));
    ob::RealVectorBounds bounds(static_cast<unsigned int>(linear.size()));
    for (std::size_t k = 0; k < linear.size(); ++k) {
      bounds.setLow(static_cast<unsigned int>(k), lower_[static_cast<std::size_t>(linear[k])]);
      bounds.setHigh(static_cast<unsigned int>(k), upper_[static_cast<std::size_t>(linear[k])]);
      rv->setDimensionName(static_cast<unsigned int>(k),
                           names_[static_cast<std::size_t>(linear[k])]);
    }
    rv->setBounds(bounds);
    seedRealVector(*rv, sampler_seeds);
    vector_space = rv;
  }
  real_to_group_ = linear;
  real_to_group_.insert(real_to_group_.end(), angles.begin(), angles.end());
  std::ostringstream text;
  if (!linear.empty()) text << "R^" << linear.size();
  if (!angles.empty()) text << (linear.empty() ? "" : " x ") << "SO2^" << angles.size();
  description_ = text.str();
  if (angles.empty()) {
    space_ = vector_space;
    real_vector_ = true;
    return;
  }
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  if (vector_space) compound->addSubspace(vector_space, 1.0);
  for (std::size_t k = 0; k < angles.size(); ++k) {
    auto so2 = std::make_shared<ob::SO2StateSpace>();
    seedSO2(*so2, sampler_seeds);
    compound->addSubspace(so2, 1.0);
  }
  compound->lock();
  space_ = compound;
}

void GroupSpace::toState(const Eigen::VectorXd& values, ob::State* state) const {
  std::vector<double> reals(real_to_group_.size());
  for (std::size_t k = 0; k < reals.size(); ++k) {
    const auto i = static_cast<std::size_t>(real_to_group_[k]);
    const double v = values[static_cast<Eigen::Index>(i)];
    reals[k] = angular_[i] ? wrapAngle(v) : v;
  }
  space_->copyFromReals(state, reals);
}

// The planner's inner loop reads states through these two: their scratch is kept per thread
// (a std::vector per call was about 5% of a MotionBenchMaker query in malloc and free).
void GroupSpace::fromState(const ob::State* state, Eigen::VectorXd& values) const {
  values.resize(static_cast<Eigen::Index>(names_.size()));
  if (real_vector_) {  // an arm without continuous joints: the values as they are stored
    const double* reals = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t k = 0; k < real_to_group_.size(); ++k) values[real_to_group_[k]] = reals[k];
    return;
  }
  thread_local std::vector<double> reals;
  space_->copyToReals(reals, state);
  for (std::size_t k = 0; k < reals.size(); ++k) values[real_to_group_[k]] = reals[k];
}

double GroupSpace::stepDistance(const ob::State* a, const ob::State* b) const {
  if (real_vector_) {
    const double* ra = a->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* rb = b->as<ob::RealVectorStateSpace::StateType>()->values;
    double sum = 0.0;
    for (std::size_t k = 0; k < real_to_group_.size(); ++k)
      sum += (rb[k] - ra[k]) * (rb[k] - ra[k]);
    return std::sqrt(sum);
  }
  thread_local std::vector<double> ra, rb;
  space_->copyToReals(ra, a);
  space_->copyToReals(rb, b);
  double sum = 0.0;
  for (std::size_t k = 0; k < ra.size(); ++k) {
    double d = rb[k] - ra[k];
    if (angular_[static_cast<std::size_t>(real_to_group_[k])]) d = wrapAngle(d);
    sum += d * d;
  }
  return std::sqrt(sum);
}

std::string GroupSpace::outOfBounds(const Eigen::VectorXd& values) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (angular_[i]) continue;
    const double v = values[static_cast<Eigen::Index>(i)];
    // A hair of tolerance: limits read from text and values computed by IK sit on them.
    const double tol = 1e-9 * std::max(1.0, std::abs(v));
    if (!std::isfinite(v) || v < lower_[i] - tol || v > upper_[i] + tol) {
      std::ostringstream text;
      text << "variable '" << names_[i] << "' = " << v << " is outside [" << lower_[i] << ", "
           << upper_[i] << "]";
      return text.str();
    }
  }
  return {};
}

std::vector<Eigen::VectorXd> GroupSpace::unwrap(const std::vector<Eigen::VectorXd>& wrapped,
                                                const Eigen::VectorXd& start) const {
  std::vector<Eigen::VectorXd> out;
  out.reserve(wrapped.size());
  for (std::size_t w = 0; w < wrapped.size(); ++w) {
    if (w == 0) {
      out.push_back(start);
      continue;
    }
    Eigen::VectorXd q = wrapped[w];
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (!angular_[i]) continue;
      const auto e = static_cast<Eigen::Index>(i);
      q[e] = out.back()[e] + so2Step(wrapped[w - 1][e], wrapped[w][e]);
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace refinery::detail
