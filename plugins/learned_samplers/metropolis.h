#pragma once
/// @file
/// Metropolis sampling from an unnormalised density over an axis-aligned box.

#include <functional>

#include <Eigen/Core>

#include "refinery/parameter_sampler.h"
#include "refinery/rng.h"

namespace refinery::learned {

struct MetropolisSettings {
  int burn_in = 100;            ///< steps before the state is taken as a sample
  double proposal_scale = 0.2;  ///< proposal std per axis, as a fraction of the axis' width
  int thin = 4;                 ///< steps between the states averaged for E_q[f]
};

/// Reflects `x` into [lower, upper] per axis (folding, so any step lands inside). A
/// reflected Gaussian step is still symmetric, q(x -> y) = q(y -> x), so the plain
/// Metropolis acceptance stays exact.
void reflectInto(const Bounds& bounds, Eigen::VectorXd& x);

/// A uniform point of the bounds.
Eigen::VectorXd uniformIn(const Bounds& bounds, Rng& rng);

/// One Metropolis chain on log_density, started uniformly in the bounds. Every random
/// number comes from the Rng it is given, so a seed reproduces the chain.
class MetropolisChain {
 public:
  using LogDensity = std::function<double(const Eigen::VectorXd&)>;
  MetropolisChain(const Bounds& bounds, LogDensity log_density, double proposal_scale, Rng& rng);
  /// Advances `steps` steps.
  void advance(int steps);
  const Eigen::VectorXd& state() const { return x_; }
  std::size_t accepted() const { return accepted_; }
  std::size_t proposed() const { return proposed_; }

 private:
  const Bounds& bounds_;
  LogDensity log_density_;
  Eigen::VectorXd step_std_;
  Rng& rng_;
  Eigen::VectorXd x_;
  Eigen::VectorXd candidate_;
  double log_p_ = 0.0;
  std::size_t accepted_ = 0;
  std::size_t proposed_ = 0;
};

}  // namespace refinery::learned
