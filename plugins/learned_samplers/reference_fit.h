#pragma once
/// @file
/// Maximum-likelihood fit of an exp-linear density q(x) ∝ exp(θᵀf(x)) to reference values
/// (the learned sampler's warm start). Per context c the data are the mean of f over the
/// reference's values there, μ_c, and f at uniform points of the bounds, F_c, whose
/// softmax weights estimate q's normaliser. The objective
///
///   J(θ) = (1/C) Σ_c [θᵀμ_c − log mean_i exp(θᵀF_c,i)] − (l2/2) |θ|²
///
/// is concave, 0 at θ = 0 (the uniform density), and its maximum is where the reference's
/// feature means equal q's up to l2 θ (moment matching), found by damped Newton steps.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace refinery::learned {

struct ReferenceExample {
  Eigen::VectorXd mean;     ///< μ_c
  Eigen::MatrixXd uniform;  ///< F_c, one row per uniform point
};

struct ReferenceFitResult {
  Eigen::VectorXd theta;
  int iterations = 0;
  double gradient_norm = 0.0;
  double objective = 0.0;  ///< J(θ): nats per value gained over the uniform density
};

/// Throws std::invalid_argument when the examples are empty or of different lengths.
ReferenceFitResult fitReference(const std::vector<ReferenceExample>& examples, double l2,
                                int max_iterations = 100);

/// q's feature mean in one context, E_q[f] ≈ Σ_i softmax(θᵀF)_i F_i (tests and the fit).
Eigen::VectorXd weightedMean(const ReferenceExample& example, const Eigen::VectorXd& theta);

}  // namespace refinery::learned
