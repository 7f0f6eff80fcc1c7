#pragma once
/// @file
/// ParameterSampler: proposes values for one type of continuous plan parameter (a grasp
/// pose, a putdown pose, a base pose). LearnableSampler adds the policy-gradient hooks.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "refinery/geometry.h"
#include "refinery/rng.h"

namespace refinery {

class Scene;
class SceneState;
struct PlanParameter;
struct PlanStepInfo;

/// An axis-aligned box in the parameter's own coordinates.
struct Bounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  int dimension() const { return static_cast<int>(lower.size()); }
  /// Whether x has the box's dimension and lies inside it (a NaN never does).
  bool contains(const Eigen::VectorXd& x, double tolerance = 0.0) const;
  /// The first coordinate of x (of the box's dimension) outside the box by more than
  /// `tolerance`, or a NaN; -1 when there is none.
  int firstOutside(const Eigen::VectorXd& x, double tolerance = 0.0) const;
};

/// A sampled value, in the parameter's coordinates (inside its Bounds).
struct ParameterValue {
  Eigen::VectorXd values;
};

/// Everything a sampler may look at when it proposes a value.
struct SampleContext {
  std::string parameter;  ///< the symbolic pose reference, e.g. "gp_can1"
  std::string type;       ///< the parameter type, e.g. "grasp_pose_left"; one sampler per type
  std::string target;     ///< the object or location the parameter refers to, e.g. "can1"
  std::string role;       ///< what the parameter is for (plan_steps.h: "grasp", "place", ...)
  Bounds bounds;          ///< where values may lie
  Pose frame = Pose::Identity();      ///< world pose of the frame the bounds are expressed in
  const Scene* scene = nullptr;       ///< may be null (unit tests)
  const SceneState* state = nullptr;  ///< may be null (unit tests)
  /// The plan's parameters with their current values (features of the other parameters,
  /// e.g. the grasp given the current putdown); `index` is this parameter's position in it.
  /// May be null (unit tests).
  const std::vector<PlanParameter>* parameters = nullptr;
  int index = -1;
  /// The symbolic plan's steps, typed (plan_steps.h): actions, arguments with their PDDL
  /// types and roles, and which parameters each binds. May be null (unit tests).
  const std::vector<PlanStepInfo>* steps = nullptr;
};

/// Thread-safety: one instance serves one thread.
class ParameterSampler {
 public:
  ParameterSampler() = default;
  ParameterSampler(const ParameterSampler&) = delete;
  ParameterSampler& operator=(const ParameterSampler&) = delete;
  virtual ~ParameterSampler();

  /// A value inside context.bounds. Deterministic given the context and the Rng's state.
  virtual ParameterValue sample(const SampleContext& context, Rng& rng) = 0;

  /// Whether enumerate() lists a finite set of values (needed by backtracking refinement).
  virtual bool canEnumerate() const { return false; }
  /// The discrete values, in the order backtracking tries them. Throws PluginError when
  /// canEnumerate() is false.
  virtual std::vector<ParameterValue> enumerate(const SampleContext& context) const;
};

/// A sampler whose distribution is trained by policy gradient (Chitnis et al. 2016, Sec. V).
class LearnableSampler : public ParameterSampler {
 public:
  ~LearnableSampler() override;

  /// The reward earned by the most recent sample of this sampler.
  virtual void observe(double reward) = 0;
  /// Ends an episode: one gradient step of size `step_size` (alpha) from the samples and
  /// rewards since the last update, per parameter type this sampler serves.
  virtual void update(double step_size) = 0;
  /// The unnormalised log density log q(x) = theta_type . f(context, x) of a value inside
  /// context.bounds (for plots and tests).
  virtual double logDensity(const SampleContext& context, const Eigen::VectorXd& x) const = 0;
  /// The weights as YAML: {features: [names], theta: {<type>: [numbers]}} — one weight
  /// vector per parameter type this sampler has served or loaded. load() checks them
  /// against the configuration and throws ConfigError naming `source` and what differs.
  virtual YAML::Node save() const = 0;
  virtual void load(const YAML::Node& weights, const std::string& source) = 0;

  /// Warm start (not in the paper; training.warm_start in docs/learning.md): remembers one
  /// context with the values a reference distribution (e.g. the hand-coded sampler) gives
  /// there, all equally likely, for fitReference(). `rng` serves any sampling the fit needs
  /// later (its estimate of the normaliser). The default throws PluginError: the sampler
  /// cannot be warm-started.
  virtual void addReference(const SampleContext& context,
                            const std::vector<Eigen::VectorXd>& values, Rng& rng);
  /// Fits the weights of every type addReference() saw to those values by maximum
  /// likelihood (with an L2 penalty of `l2` |theta|^2 / 2), replacing the weights it had,
  /// and forgets the references. Returns one line per type saying what the fit reached.
  virtual std::vector<std::string> fitReference(double l2);
};

}  // namespace refinery
