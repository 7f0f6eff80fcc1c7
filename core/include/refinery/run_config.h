#pragma once
/// @file
/// RunConfig: one YAML file that describes a run. Relative paths resolve against the
/// file's folder; every key is checked, and an unknown one is an error naming its line and
/// the valid keys. What the config leaves out of `domain:` and the three `plugins:` entries
/// below comes from the default config (default_config.h, examples/defaults.yaml).
///
///   robot: ../models/pr2_lite/pr2_lite.urdf
///   domain: {plugin: pick_place}            # the domain plugin, with its own settings
///   problem: {scenario: paper, number: 2}   # read by the domain: a generator or {scene: FILE,
///   goal: ...} seed: 1 plugin_paths: [../../build/lib/refinery/plugins] plugins:
///     task_planner:    {plugin: ff}
///     motion_planner:  {plugin: ompl, planner: RRTConnect, time_limit: 0.2}
///     collision_world: {plugin: bullet}
///     samplers:
///       grasp_pose:   {plugin: uniform}
///   refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 60}
///   training:   {problems: 20, samples_per_problem: 16, episode_length: 4, step_size: 0.05,
///                rewards: {ik_infeasible: -1, ik_feasible: 3, motion_failure: -3, motion_success:
///                5}}
///   timing: {acceleration: 1.5}       # limits of the timed trajectories; optional
///   weights: weights/scenario1.yaml   # trained by `refinery train`; optional

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/plugin.h"
#include "refinery/plugin_context.h"

namespace refinery {

/// One `{plugin: NAME, ...settings}` entry of the config.
struct PluginSpec {
  std::string plugin;    ///< the registered plugin name
  YAML::Node settings;   ///< the whole mapping as written (`plugin:` included)
  std::string key_path;  ///< e.g. "plugins.samplers.grasp_pose"
  PluginInterface interface = PluginInterface::Sampler;
};

/// Where the problem comes from: the config's `problem:` mapping, read by the domain.
struct ProblemSpec {
  YAML::Node settings;  ///< the whole mapping (undefined when the config has none)
  bool has_seed() const { return settings.IsMap() && settings["seed"].IsDefined(); }
};

struct RefinementSettings {
  std::string algorithm = "randomized";  ///< randomized | backtracking
  int max_iterations = 100;              ///< Algorithm 1's N (resamples per refinement)
  int max_replans = 5;                   ///< task plans tried after the first
  /// Return to the task planner once the same new failure facts came this often in one
  /// refinement (randomized only; 0: Algorithm 1's fixed max_iterations alone).
  int return_after_repeats = 0;
  /// Forget the learned failure facts once this many refinements in a row raised none
  /// (the same plan refined again each time, its failure one the facts cannot express, such
  /// as a base pose where the tucked arms meet the table): planning starts over without
  /// them, as when they leave no plan. 0: only then.
  int forget_facts_after = 5;
  /// Which failure a refinement that gives up raises as facts: `last` (Algorithm 1) or
  /// `most_frequent` (the new facts its failures named most often; randomized only).
  std::string raise = "last";
  /// When to return to the task planner: `fixed` (Algorithm 1's max_iterations) or
  /// `learned` (refinement_rules.h: once progress stalls for the fitted patience; never on
  /// the last two plans max_replans allows). Randomized only; `learned` needs a weights file
  /// with refinement_rules, which training writes when either rule is learned.
  std::string return_rule = "fixed";
  /// Which parameter of a failure to resample: `uniform` (Algorithm 1) or `learned`
  /// (by the fitted resolve rates of refinement_rules.h).
  std::string resample_rule = "uniform";
  bool learnedRules() const { return return_rule == "learned" || resample_rule == "learned"; }
  double time_limit_s = 60.0;  ///< whole run
};

/// The rewards of Chitnis et al. 2016, Sec. V-A (`training: {rewards: {...}}`).
struct RewardSettings {
  double ik_infeasible = -1.0;   ///< a sample that has no IK solution
  double ik_feasible = 3.0;      ///< a sample that has one
  double motion_failure = -3.0;  ///< a motion-planning failure or precondition violation
  double motion_success = 5.0;   ///< a successful motion-planning call
};

class ConfigReader;

/// `training.warm_start` (not in the paper): before policy gradient, theta is fitted by
/// maximum likelihood to a reference sampler's values (docs/learning.md):
///
///   warm_start: {sampler: {plugin: baseline}, problems: 5, l2: 0.01, draws: 16}
///
/// `problems` training problems (seeds of their own) are refined by the reference sampler,
/// L resamples each, and every context a value is drawn in becomes one example: the
/// reference's enumerated values there (or `draws` samples of it when it cannot enumerate).
struct WarmStartSettings {
  bool enabled = false;
  PluginSpec sampler;  ///< the reference distribution
  int problems = 5;
  double l2 = 0.01;  ///< the penalty l2 |theta|^2 / 2 that keeps theta finite
  int draws = 16;
};

struct TrainingSettings {
  int problems = 20;             ///< N
  int samples_per_problem = 16;  ///< L
  int episode_length = 4;        ///< epsilon
  double step_size = 0.05;       ///< alpha
  RewardSettings rewards;
  /// Not in the paper: hand the samplers each reward minus the running mean of the rewards
  /// that sampler has had (a baseline, the usual variance reduction of REINFORCE), so that
  /// a constant reward (e.g. every putdown failing) no longer makes theta a random walk.
  /// The recorded episode rewards stay the raw ones.
  bool reward_baseline = false;
  /// The paper's −3 "upon motion planning failure or action precondition violation" also
  /// for a step refused before any motion-planner call (a straight piece in collision, an
  /// object outside its region): without it (the default, as Table I was measured) only
  /// real calls earn a motion reward, so nothing teaches the samplers to avoid such values.
  bool reward_violations = false;
  WarmStartSettings warm_start;
  /// With a learned refinement rule (RefinementSettings::learnedRules): problems run with
  /// the fixed rules after the samplers' training, whose refinements the rules are
  /// fitted from (learning/rule_fit.h).
  int rule_problems = 40;

  /// Reads a `training:` mapping (of a run config or a weights file) on top of the defaults.
  static TrainingSettings read(ConfigReader& training);
};

/// `timing:` — the limits the final trajectories are timed under (trajectory_timing.h).
/// Velocities come from the URDF's `<limit velocity>`; URDFs have no accelerations.
///
///   timing:
///     velocity: {linear: 0.5, angular: 1.0}      # m/s, rad/s where the URDF gives none
///     acceleration: {linear: 1.0, angular: 1.5}  # m/s², rad/s² of every variable
///     joints:                                    # a joint (all its variables) or a variable
///       JOINT_NAME: {velocity: 0.01, acceleration: 0.1}
///
/// `velocity` and `acceleration` also take one number for both kinds. A joint's
/// `velocity` may lower its URDF limit, not raise it. Every number must be > 0.
struct TimingSettings {
  double velocity_linear = 0.5;
  double velocity_angular = 1.0;
  double acceleration_linear = 1.0;
  double acceleration_angular = 1.5;
  struct Joint {
    double velocity = 0.0;      ///< 0: not set
    double acceleration = 0.0;  ///< 0: not set
    std::string where;          ///< "file:line:col: timing.joints.NAME", for errors
  };
  std::map<std::string, Joint> joints;  ///< by joint or variable name

  /// Reads a `timing:` mapping on top of the defaults. Names under `joints:` are checked
  /// against the robot later (robotTimingLimits), when it is loaded.
  static TimingSettings read(ConfigReader& timing);
};

struct RunConfig {
  std::filesystem::path file;  ///< the config file itself
  std::filesystem::path dir;   ///< its folder (relative paths resolve here)
  std::filesystem::path robot;
  /// The robot's SRDF (`srdf:`); empty: "<urdf stem>.srdf" beside the URDF, if there.
  std::filesystem::path srdf;
  PluginSpec domain;  ///< the domain plugin (`domain: {plugin: NAME, ...}`)
  ProblemSpec problem;
  std::uint64_t seed = 1;
  std::vector<std::filesystem::path> plugin_paths;
  PluginSpec task_planner;  ///< these three: as configured, or the default config's
  PluginSpec motion_planner;
  PluginSpec collision_world;
  std::map<std::string, PluginSpec> samplers;  ///< by parameter type
  RefinementSettings refinement;
  TrainingSettings training;
  TimingSettings timing;
  /// The trained weights the learned samplers start from (`refinery train --out`); empty
  /// for none (theta = 0: uniform). `refinery run --weights` replaces it.
  std::filesystem::path weights;

  /// Reads and checks a config file. Throws ConfigError naming file, line and key.
  static RunConfig load(const std::filesystem::path& file);
  /// As load(file), but a `weights:` file that does not exist yet is accepted when
  /// `weights_must_exist` is false (`refinery train` writes it).
  static RunConfig load(const std::filesystem::path& file, bool weights_must_exist);
  /// As load(file, weights_must_exist), with `overrides` (a mapping, e.g. from the Python
  /// module) merged into the file's mapping key by key before anything is read, and then
  /// checked as strictly as the file: mappings merge recursively, anything else replaces
  /// the file's value, and a plugin entry whose `plugin:` names another plugin replaces
  /// the file's entry whole (its settings belong to the other plugin). Errors in an
  /// override name the file and the key path (an override has no line).
  static RunConfig load(const std::filesystem::path& file, bool weights_must_exist,
                        const YAML::Node& overrides);
  /// Every plugin of the run, in a fixed order (domain, task planner, motion planner,
  /// collision world, samplers by type).
  std::vector<PluginSpec> pluginSpecs() const;
  /// The PluginContext for one of its plugins.
  PluginContext contextFor(const PluginSpec& spec) const;
};

}  // namespace refinery
