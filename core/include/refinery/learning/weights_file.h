#pragma once
/// @file
/// The weights file `refinery train` writes and `weights:` / `refinery run --weights` read:
/// versioned YAML, one entry per learnable sampler of the config (its save() node), the
/// training settings and seed it came from, and snapshots of the weights during training
/// (for `refinery plot-sampler --history`).
///
///   format: refinery-weights
///   version: 1
///   config: examples/pick_place/scenario1_learned.yaml
///   seed: 1
///   training: {problems: 20, samples_per_problem: 16, episode_length: 4, step_size: 0.05}
///   samplers:
///     grasp_pose: {features: [target_distance, ...], theta: {grasp_pose_left: [0.1, ...]}}
///   refinement_rules: {stall_patience: 8, ...}   # only when rules were fitted
///   history:
///     - {problems_done: 0, mean_reward: 0, samplers: {grasp_pose: {...}}}

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/parameter_sampler.h"
#include "refinery/refinement/refinement_rules.h"
#include "refinery/run_config.h"

namespace refinery {

/// The weights of every learnable sampler at one point of training.
struct WeightsSnapshot {
  int problems_done = 0;     ///< problems trained on before the snapshot
  double mean_reward = 0.0;  ///< mean episode reward R(xi) since the previous snapshot
  std::map<std::string, YAML::Node> samplers;  ///< config sampler key -> save()
};

struct WeightsFile {
  static constexpr const char* kFormat = "refinery-weights";
  static constexpr int kVersion = 1;

  std::string config;      ///< the config trained on, as given to `refinery train`
  std::uint64_t seed = 0;  ///< the training seed
  TrainingSettings training;
  std::map<std::string, YAML::Node> samplers;  ///< config sampler key -> save(), final
  std::vector<WeightsSnapshot> history;        ///< in training order
  /// The learned refinement rules (empty: none were fitted; the file's optional
  /// `refinement_rules:`).
  RefinementRules rules;

  /// Reads and checks a file: format and version, well-formed YAML, every required key,
  /// finite theta values. Throws ConfigError naming the file (and line where known).
  static WeightsFile read(const std::filesystem::path& file);
  /// The YAML text (the format above).
  std::string toYaml() const;
  /// Writes toYaml() atomically (a reader never sees half a file).
  void write(const std::filesystem::path& file) const;
};

/// Hands each learnable sampler of `samplers_by_key` (config sampler key -> sampler) its
/// node of `weights.samplers` via LearnableSampler::load. Throws ConfigError naming
/// `source` when a learnable sampler has no entry, or an entry names a sampler the config
/// does not have or that is not learnable; load() itself names what differs.
void loadWeights(const WeightsFile& weights, const std::string& source,
                 const std::map<std::string, ParameterSampler*>& samplers_by_key);

}  // namespace refinery
