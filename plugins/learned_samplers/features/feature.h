#pragma once
/// @file
/// Features of the learned sampler: f(s, p, x) for one parameter value x. A Feature adds
/// one or more numbers, each normalised to roughly [-1, 1] or [0, 1] so that one step size
/// serves all of them (docs/learned-samplers.md lists every formula).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/config.h"
#include "refinery/parameter_sampler.h"

namespace refinery::learned {

/// A body that may be in the way: a movable body other than the one the parameter is about
/// (where it is now), or a fixed body such as a post (tables, which carry the objects, are
/// never obstructions).
struct Obstruction {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world position of its frame
  double radius = 0.0;                                 ///< horizontal radius of its shapes
  bool fixed = false;                                  ///< a fixed body, not a movable one
};

/// What the features need of a SampleContext, computed once per sample() call because it
/// does not depend on x (the Metropolis chain evaluates the features hundreds of times).
struct FeatureContext {
  const SampleContext* sample = nullptr;
  int dimension = 0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< the bounds' frame origin (world)
  /// The object the parameter is about (never an obstruction): context.target, or the object
  /// the plan's grasp or putdown using the parameter moves (a putdown's target, and that of
  /// a base pose next to a region, is the region).
  std::string subject;
  std::vector<Obstruction> obstructions;  ///< movable, then fixed; empty without a scene
  /// Horizontal world direction the plan's partner pose approaches its target from
  /// (target minus pre-pose, unit): the putdown of a grasp, the grasp of a putdown.
  std::optional<Eigen::Vector2d> partner_approach;
  /// World position of the plan's base pose for the operator using this parameter.
  std::optional<Eigen::Vector3d> base_position;
};

/// Builds the FeatureContext; every part the context lacks (scene, state, parameters,
/// operators) is left empty.
FeatureContext makeFeatureContext(const SampleContext& context);

/// One value x seen by the features.
struct FeaturePoint {
  const Eigen::VectorXd* x = nullptr;               ///< in the bounds' coordinates
  Eigen::Vector3d world = Eigen::Vector3d::Zero();  ///< frame * x (3-D) or frame * (x, y, 0)
};

/// The world position of a value: frame * x for 3-D values, frame * (x, y, 0) for 2-D ones
/// (base poses), frame * (x, 0, 0) for 1-D ones.
Eigen::Vector3d worldPosition(const Pose& frame, const Eigen::VectorXd& x);

/// One named block of features.
class Feature {
 public:
  virtual ~Feature();
  /// How many numbers it adds for values of `dimension` coordinates.
  virtual int size(int /*dimension*/) const { return 1; }
  /// Whether size() depends on the dimension.
  virtual bool sizeDependsOnDimension() const { return false; }
  /// Writes size(context.dimension) numbers to `out`.
  virtual void evaluate(const FeatureContext& context, const FeaturePoint& point,
                        double* out) const = 0;
};

/// Makes a feature from its settings (an empty mapping when the config names it alone).
using FeatureFactory = std::unique_ptr<Feature> (*)(ConfigReader& settings);

struct FeatureEntry {
  const char* name;
  const char* summary;
  FeatureFactory make;
  /// The plan roles (plan_steps.h) it reads from the plan's steps: a domain that lacks one
  /// of them cannot feed it, which the sampler's factory reports at config time.
  std::vector<const char*> plan_roles = {};
};

/// The features the config may name, in documentation order.
const std::vector<FeatureEntry>& featureTable();

// One factory per feature, each in its own file.
std::unique_ptr<Feature> makeTargetDistance(ConfigReader& settings);
std::unique_ptr<Feature> makeObstructionDistance(ConfigReader& settings);
std::unique_ptr<Feature> makeObstructionApproach(ConfigReader& settings);
std::unique_ptr<Feature> makeHeight(ConfigReader& settings);
std::unique_ptr<Feature> makeRbf(ConfigReader& settings);
std::unique_ptr<Feature> makePutdownAlignment(ConfigReader& settings);
std::unique_ptr<Feature> makeGraspAlignment(ConfigReader& settings);
std::unique_ptr<Feature> makeBaseAlignment(ConfigReader& settings);

/// Cosine of the angle between two horizontal vectors; 0 when either is (nearly) zero.
double horizontalCosine(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace refinery::learned
