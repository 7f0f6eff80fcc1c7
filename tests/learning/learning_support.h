#pragma once
// Helpers of the learned-sampler tests: a sampler from YAML settings, 1-D and 3-D
// contexts, numerical integration over an interval, the Kolmogorov-Smirnov statistic.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "learned_sampler.h"
#include "refinery/config.h"

namespace refinery::learned::testing {

inline std::unique_ptr<LearnedSampler> makeLearned(const std::string& yaml) {
  ConfigReader reader(YAML::Load(yaml), "test.yaml", "sampler");
  reader.allow("plugin");
  LearnedSettings settings = readLearnedSettings(reader);
  reader.finish();
  return std::make_unique<LearnedSampler>(std::move(settings));
}

/// A 1-D parameter on [lo, hi] with no scene.
inline SampleContext lineContext(double lo = 0.0, double hi = 1.0, const std::string& type = "t") {
  SampleContext context;
  context.parameter = "p";
  context.type = type;
  context.bounds.lower = Eigen::VectorXd::Constant(1, lo);
  context.bounds.upper = Eigen::VectorXd::Constant(1, hi);
  return context;
}

/// The 30 cm cube of a grasp or putdown.
inline SampleContext cubeContext(const std::string& type = "grasp_pose_left") {
  SampleContext context;
  context.parameter = "gp_can1_left";
  context.type = type;
  context.target = "can1";
  context.bounds.lower = Eigen::Vector3d::Constant(-0.15);
  context.bounds.upper = Eigen::Vector3d::Constant(0.15);
  return context;
}

inline Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

/// Composite Simpson integral of g over [lo, hi] with n (even) intervals.
inline double integrate(const std::function<double(double)>& g, double lo, double hi,
                        int n = 4000) {
  const double h = (hi - lo) / n;
  double sum = g(lo) + g(hi);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * g(lo + i * h);
  return sum * h / 3.0;
}

/// sup |F_n - F| of the samples against the CDF F.
inline double ksStatistic(std::vector<double> samples, const std::function<double(double)>& cdf) {
  std::sort(samples.begin(), samples.end());
  const double n = static_cast<double>(samples.size());
  double d = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double f = cdf(samples[i]);
    d = std::max({d, (i + 1) / n - f, f - i / n});
  }
  return d;
}

/// The Kolmogorov-Smirnov critical value at significance 0.001 for n samples (asymptotic:
/// sqrt(-ln(0.0005) / 2) / sqrt(n)).
inline double ksCritical001(std::size_t n) {
  return std::sqrt(-std::log(0.0005) / 2.0) / std::sqrt(static_cast<double>(n));
}

}  // namespace refinery::learned::testing
