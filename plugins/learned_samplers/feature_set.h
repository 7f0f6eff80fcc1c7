#pragma once
/// @file
/// The configured list of features: f(s, p, x) as one vector.

#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "features/feature.h"

namespace refinery::learned {

class FeatureSet {
 public:
  /// Reads the `features:` list: names, or single-key mappings {name: {settings}}. Throws
  /// ConfigError at the entry for an unknown name (listing the valid ones) or bad settings.
  /// `key_path` is the list's own path, e.g. "plugins.samplers.grasp_pose.features".
  static FeatureSet fromYaml(const YAML::Node& list, const std::string& file,
                             const std::string& key_path);
  /// The features of these names with default settings (throws ConfigError for unknown ones).
  static FeatureSet named(const std::vector<std::string>& names);

  const std::vector<std::string>& names() const { return names_; }
  /// Length of f for values of `dimension` coordinates.
  int size(int dimension) const;
  /// Whether size() depends on the dimension (rbf).
  bool sizeDependsOnDimension() const;
  /// f(context, x).
  Eigen::VectorXd evaluate(const FeatureContext& context, const Eigen::VectorXd& x) const;
  /// Same, into `out` (resized); avoids an allocation per Metropolis step.
  void evaluateInto(const FeatureContext& context, const Eigen::VectorXd& x,
                    Eigen::VectorXd& out) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::shared_ptr<const Feature>> features_;
};

}  // namespace refinery::learned
