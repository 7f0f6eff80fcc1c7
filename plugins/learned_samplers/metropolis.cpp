#include "metropolis.h"

#include <cmath>

namespace refinery::learned {

void reflectInto(const Bounds& bounds, Eigen::VectorXd& x) {
  for (Eigen::Index a = 0; a < x.size(); ++a) {
    const double lo = bounds.lower[a];
    const double width = bounds.upper[a] - lo;
    if (width <= 0.0) {
      x[a] = lo;
      continue;
    }
    if (x[a] >= lo && x[a] <= bounds.upper[a]) continue;  // inside: exactly as proposed
    double y = std::fmod(x[a] - lo, 2.0 * width);
    if (y < 0.0) y += 2.0 * width;
    if (y > width) y = 2.0 * width - y;
    x[a] = lo + y;
  }
}

Eigen::VectorXd uniformIn(const Bounds& bounds, Rng& rng) {
  Eigen::VectorXd x(bounds.dimension());
  for (Eigen::Index a = 0; a < x.size(); ++a) x[a] = rng.uniform(bounds.lower[a], bounds.upper[a]);
  return x;
}

MetropolisChain::MetropolisChain(const Bounds& bounds, LogDensity log_density,
                                 double proposal_scale, Rng& rng)
    : bounds_(bounds),
      log_density_(std::move(log_density)),
      step_std_(proposal_scale * (bounds.upper - bounds.lower)),
      rng_(rng),
      x_(uniformIn(bounds, rng)) {
  log_p_ = log_density_(x_);
}

void MetropolisChain::advance(int steps) {
  for (int s = 0; s < steps; ++s) {
    candidate_.resize(x_.size());
    for (Eigen::Index a = 0; a < x_.size(); ++a)
      candidate_[a] = x_[a] + step_std_[a] * rng_.normal();
    reflectInto(bounds_, candidate_);
    const double log_p = log_density_(candidate_);
    ++proposed_;
    // Symmetric proposal: accept with probability min(1, p(candidate) / p(x)).
    const double delta = log_p - log_p_;
    if (delta >= 0.0 || rng_.uniform01() < std::exp(delta)) {
      x_.swap(candidate_);
      log_p_ = log_p;
      ++accepted_;
    }
  }
}

}  // namespace refinery::learned
