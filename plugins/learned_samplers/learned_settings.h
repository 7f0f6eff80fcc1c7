#pragma once
/// @file
/// The settings of a `learned` sampler, read strictly from its config mapping:
///
///     grasp_pose:
///       plugin: learned
///       features: [target_distance, obstruction_distance, {rbf: {k: 3, width: 1.0}}]
///       metropolis: {burn_in: 100, proposal_scale: 0.2, thin: 4}
///       expectation_samples: 32

#include "feature_set.h"
#include "metropolis.h"
#include "refinery/config.h"

namespace refinery::learned {

struct LearnedSettings {
  FeatureSet features;
  MetropolisSettings metropolis;
  /// Chain states (every `thin` steps of an independent chain) averaged for E_q[f].
  int expectation_samples = 32;
};

/// The features used when the config names none.
std::vector<std::string> defaultFeatureNames();

/// Reads features, metropolis and expectation_samples from `reader` (the caller allows
/// `plugin` and calls finish()).
LearnedSettings readLearnedSettings(ConfigReader& reader);

}  // namespace refinery::learned
