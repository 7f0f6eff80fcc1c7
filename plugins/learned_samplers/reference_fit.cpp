#include "reference_fit.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace refinery::learned {

namespace {

/// Softmax weights of θᵀF's rows, and log mean exp(θᵀF), stable for large θ.
Eigen::VectorXd softmax(const Eigen::MatrixXd& features, const Eigen::VectorXd& theta,
                        double& log_mean_exp) {
  const Eigen::VectorXd scores = features * theta;
  const double top = scores.maxCoeff();
  Eigen::VectorXd w = (scores.array() - top).exp().matrix();
  const double sum = w.sum();
  log_mean_exp = top + std::log(sum / static_cast<double>(features.rows()));
  return w / sum;
}

struct Evaluation {
  double objective = 0.0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd curvature;  ///< −Hessian: mean covariance of f under q, plus l2 I
};

Evaluation evaluate(const std::vector<ReferenceExample>& examples, const Eigen::VectorXd& theta,
                    double l2, bool with_curvature) {
  const Eigen::Index d = theta.size();
  Evaluation e;
  e.gradient = Eigen::VectorXd::Zero(d);
  if (with_curvature) e.curvature = Eigen::MatrixXd::Zero(d, d);
  for (const auto& example : examples) {
    double log_mean_exp = 0.0;
    const Eigen::VectorXd w = softmax(example.uniform, theta, log_mean_exp);
    const Eigen::VectorXd mean_q = example.uniform.transpose() * w;
    e.objective += theta.dot(example.mean) - log_mean_exp;
    e.gradient += example.mean - mean_q;
    if (with_curvature) {
      const Eigen::MatrixXd centred = example.uniform.rowwise() - mean_q.transpose();
      e.curvature += centred.transpose() * w.asDiagonal() * centred;
    }
  }
  const double n = static_cast<double>(examples.size());
  e.objective = e.objective / n - 0.5 * l2 * theta.squaredNorm();
  e.gradient = e.gradient / n - l2 * theta;
  if (with_curvature) {
    e.curvature /= n;
    e.curvature.diagonal().array() += l2;
  }
  return e;
}

}  // namespace

Eigen::VectorXd weightedMean(const ReferenceExample& example, const Eigen::VectorXd& theta) {
  double unused = 0.0;
  return example.uniform.transpose() * softmax(example.uniform, theta, unused);
}

ReferenceFitResult fitReference(const std::vector<ReferenceExample>& examples, double l2,
                                int max_iterations) {
  if (examples.empty()) throw std::invalid_argument("fitReference: no examples");
  const Eigen::Index d = examples.front().mean.size();
  for (const auto& example : examples) {
    if (example.mean.size() != d || example.uniform.cols() != d || example.uniform.rows() == 0)
      throw std::invalid_argument("fitReference: examples of different feature lengths");
  }
  ReferenceFitResult result;
  result.theta = Eigen::VectorXd::Zero(d);
  Evaluation current = evaluate(examples, result.theta, l2, true);
  for (; result.iterations < max_iterations; ++result.iterations) {
    if (current.gradient.norm() < 1e-8) break;
    const Eigen::VectorXd step = current.curvature.ldlt().solve(current.gradient);
    // Backtracking: J is concave, so a short enough Newton step always gains.
    double t = 1.0;
    Eigen::VectorXd next = result.theta + step;
    double objective = evaluate(examples, next, l2, false).objective;
    while (objective < current.objective && t > 1e-6) {
      t *= 0.5;
      next = result.theta + t * step;
      objective = evaluate(examples, next, l2, false).objective;
    }
    if (objective < current.objective) break;
    result.theta = next;
    current = evaluate(examples, result.theta, l2, true);
  }
  result.gradient_norm = current.gradient.norm();
  result.objective = current.objective;
  return result;
}

}  // namespace refinery::learned
