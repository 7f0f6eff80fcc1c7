#include "ompl_motion_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <sstream>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include "base_shortcut.h"
#include "group_space.h"
#include "motion_validation.h"
#include "planner_registry.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"

namespace refinery::detail {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kPi = 3.14159265358979323846;
// Random shortcut attempts on a base path after OMPL's simplification; each costs a few
// checks at the search's step when it fails, and base paths have few waypoints.
constexpr int kBaseShortcutAttempts = 30;

std::uint_fast32_t seed32(Rng& rng) {
  const auto seed = static_cast<std::uint_fast32_t>(rng.next() & 0xffffffffULL);
  return seed == 0 ? 1 : seed;
}

// A state is valid when the robot, at the start state with the group's variables replaced,
// touches nothing it may not touch. OMPL calls isValid() const, hence the mutable scratch.
class WorldValidityChecker final : public ob::StateValidityChecker {
 public:
  WorldValidityChecker(const ob::SpaceInformationPtr& si, const GroupSpace& space,
                       const JointGroup& group, const RobotState& start, CollisionWorld& world,
                       std::atomic<std::size_t>& checked)
      : ob::StateValidityChecker(si),
        space_(space),
        group_(group),
        state_(start),
        world_(world),
        checked_(checked) {}

  bool isValid(const ob::State* state) const override {
    space_.fromState(state, values_);
    return isValidValues(values_, nullptr);
  }

  /// Group values (unwrapped is fine) -> collision-free? Fills `report` when given.
  bool isValidValues(const Eigen::VectorXd& values, CollisionReport* report) const {
    state_.setGroupPositions(group_, values);
    world_.setRobotState(state_);
    checked_.fetch_add(1, std::memory_order_relaxed);
    return !world_.inCollision(report);
  }

  /// The first of the group states (the columns) in collision, or -1. Counts the states a
  /// one-at-a-time check would have visited, whatever the world checked to decide.
  long firstInvalid(const Eigen::MatrixXd& columns) const {
    const long bad = world_.firstCollidingState(state_, group_.variables, columns);
    checked_.fetch_add(
        bad < 0 ? static_cast<std::size_t>(columns.cols()) : static_cast<std::size_t>(bad) + 1,
        std::memory_order_relaxed);
    return bad;
  }

 private:
  const GroupSpace& space_;
  const JointGroup& group_;
  mutable RobotState state_;
  CollisionWorld& world_;
  std::atomic<std::size_t>& checked_;
  mutable Eigen::VectorXd values_;
};

// PathSimplifier's rng_ is protected; reseeding it keeps shortcutting reproducible.
class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// OMPL's PathSimplifier::simplify, step for step, except that B-spline smoothing (most of
// its cost, and what multiplies the waypoints) runs only when asked, and that every step
// honours the time limit (OMPL's atLeastOnce runs its whole first pass regardless).
void simplifyPath(og::PathSimplifier& simplifier, og::PathGeometric& path,
                  const ob::PlannerTerminationCondition& ptc, bool smooth) {
  bool more = !ptc && simplifier.reduceVertices(path);
  if (!ptc) simplifier.collapseCloseVertices(path);
  for (int times = 0; more && times < 5 && !ptc; ++times) more = simplifier.reduceVertices(path);
  for (int times = 0; times < 5 && !ptc; ++times) {
    // Shortcuts between any two points of the path (rangeRatio 1), not only nearby ones:
    // at the search's coarse step they are cheap, and a shorter path costs fewer checks
    // in the final re-validation.
    const bool shortcut = simplifier.shortcutPath(path, 0, 0, 1.0);
    if (!(simplifier.reduceVertices(path) || shortcut)) break;
  }
  if (smooth && !ptc) simplifier.smoothBSpline(path, 3, path.length() / 100.0);
}

struct ClearOnExit {
  explicit ClearOnExit(ob::PlannerPtr p) : planner(std::move(p)) {}
  ClearOnExit(const ClearOnExit&) = delete;
  ClearOnExit& operator=(const ClearOnExit&) = delete;
  ~ClearOnExit() { planner->clear(); }
  ob::PlannerPtr planner;
};

std::string describeContacts(const CollisionReport& report) {
  std::string out;
  for (const Contact& c : report.contacts)
    out += (out.empty() ? "" : ", ") + c.body_a + " <-> " + c.body_b;
  return out.empty() ? "no pair reported" : out;
}

ob::PlannerTerminationCondition untilDeadline(const Deadline& deadline) {
  return ob::PlannerTerminationCondition([deadline] { return deadline.expired(); });
}

// Ends a search at its deadline or once it has made `budget` collision checks (0: no
// budget). The check count depends only on the seed, so a search the budget ends, ends
// alike on every machine and under any load. (Atomic: PRM evaluates the condition on a
// second thread while the first one checks states.)
ob::PlannerTerminationCondition untilDeadlineOrChecks(const Deadline& deadline,
                                                      const std::atomic<std::size_t>& checked,
                                                      std::size_t budget) {
  const std::size_t stop_at = checked.load() + budget;
  return ob::PlannerTerminationCondition([deadline, &checked, budget, stop_at] {
    return (budget > 0 && checked >= stop_at) || deadline.expired();
  });
}

/// Why a call ends without a path.
struct PlanFailure {
  MotionStatus status;
  std::string message;
  bool revalidation = false;  ///< a path was found but failed the final check
};

// The steps of one plan() call take this one argument rather than five.
struct CallContext {
  const OmplSettings& settings;
  const ob::SpaceInformationPtr& si;
  StepMotionValidator& validator;
  bool base_shortcuts;  ///< an SE2 base with base_shortcuts on (base_shortcut.h)
  const std::atomic<std::size_t>& checked;
  const Deadline& deadline;
  std::string where;  ///< "group '...'", for the messages
};

// Start and goal must be within bounds and collision-free before any search; `collisions`
// is left with the contacts of the first one in collision.
std::optional<PlanFailure> checkEndpoints(const CallContext& call, const GroupSpace& group_space,
                                          const WorldValidityChecker& checker,
                                          const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                          CollisionReport& collisions) {
  const std::string& where = call.where;
  if (const std::string bad = group_space.outOfBounds(start); !bad.empty())
    return PlanFailure{MotionStatus::InvalidStart,
                       "start of " + where + " is out of bounds: " + bad};
  if (!checker.isValidValues(start, &collisions))
    return PlanFailure{MotionStatus::InvalidStart,
                       "start of " + where + " is in collision: " + describeContacts(collisions)};
  if (const std::string bad = group_space.outOfBounds(goal); !bad.empty())
    return PlanFailure{MotionStatus::InvalidGoal, "goal of " + where + " is out of bounds: " + bad};
  collisions.clear();
  if (!checker.isValidValues(goal, &collisions))
    return PlanFailure{MotionStatus::InvalidGoal,
                       "goal of " + where + " is in collision: " + describeContacts(collisions)};
  return std::nullopt;
}

// Runs `planner` on `pdef` until it solves it or the time limit, the deadline or the check
// budget ends it; the failure says which.
std::optional<PlanFailure> solve(const CallContext& call, ob::Planner& planner,
                                 const ob::ProblemDefinitionPtr& pdef) {
  const OmplSettings& settings = call.settings;
  for (const auto& [key, value] : settings.planner_params) planner.params().setParam(key, value);
  planner.setProblemDefinition(pdef);
  planner.setup();

  const Deadline plan_deadline = call.deadline.capped(settings.time_limit);
  const std::size_t checked_before = call.checked.load();
  const ob::PlannerStatus status =
      planner.solve(untilDeadlineOrChecks(plan_deadline, call.checked, settings.max_checks));
  if (status == ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  const bool out_of_checks =
      settings.max_checks > 0 && call.checked.load() - checked_before >= settings.max_checks;
  if (out_of_checks || plan_deadline.expired()) {
    std::ostringstream text;
    text << settings.planner << " found no path for " << call.where << " within "
         << (out_of_checks
                 ? "max_checks " + std::to_string(settings.max_checks) + " collision checks"
             : call.deadline.expired()
                 ? "the deadline"
                 : "time_limit " + std::to_string(settings.time_limit) + " s");
    return PlanFailure{MotionStatus::Timeout, text.str()};
  }
  return PlanFailure{MotionStatus::NoSolution, settings.planner + " found no path for " +
                                                   call.where +
                                                   " (OMPL status: " + status.asString() + ")"};
}

void simplify(const CallContext& call, og::PathGeometric& path, std::uint_fast32_t seed) {
  SeededSimplifier simplifier(call.si, seed);
  const Deadline simplify_deadline = call.settings.simplify_time > 0.0
                                         ? call.deadline.capped(call.settings.simplify_time)
                                         : call.deadline;
  simplifyPath(simplifier, path, untilDeadline(simplify_deadline), call.settings.smooth);
}

// With `interpolate`, the path gets the states the final check visits between its
// waypoints, up to max_waypoints in all.
void densify(const CallContext& call, og::PathGeometric& path) {
  if (!call.settings.interpolate) return;
  densifyPath(call.validator, path, call.settings.resolution, call.settings.max_waypoints);
}

// Densifies `path` and checks it at `resolution`: the index of its first invalid segment,
// or -1.
long recheck(const CallContext& call, og::PathGeometric& path) {
  densify(call, path);
  return firstInvalidSegment(call.si, call.validator, path, call.settings.resolution);
}

PlanFailure revalidationFailure(const CallContext& call, const og::PathGeometric& path, long bad,
                                const std::string& how) {
  return PlanFailure{
      MotionStatus::NoSolution,
      "the path of " + how + " for " + call.where + " failed dense re-validation at resolution " +
          std::to_string(call.settings.resolution) + " on segment " + std::to_string(bad) +
          " (of " + std::to_string(path.getStateCount() - 1) + ")",
      true};
}

// Densifies and re-checks a path with nothing to fall back to (a direct motion).
std::optional<PlanFailure> revalidate(const CallContext& call, og::PathGeometric& path,
                                      const std::string& how) {
  const long bad = recheck(call, path);
  if (bad < 0) return std::nullopt;
  return revalidationFailure(call, path, bad, how);
}

struct Seeds {
  std::uint_fast32_t planner, simplifier;
};

// OMPL's simplification, then (for a planar base) the base shortcuts, with motions checked
// at the validator's current step.
void shorten(const CallContext& call, og::PathGeometric& path, const Seeds& seeds,
             int base_attempts) {
  simplify(call, path, seeds.simplifier);
  if (call.base_shortcuts) {
    ompl::RNG rng;
    rng.setLocalSeed(seeds.simplifier);
    shortcutBase(call.si, path, rng, base_attempts, untilDeadline(call.deadline));
  }
}

// Searches with motions checked every `step`, shortens the path at that step, then
// re-validates it at `resolution` (the validator is left at `resolution`). When the
// shortened path fails (shortcuts pull a path tight against obstacles, where a coarse step
// can miss a graze; or simplify_time cut a step short), the planner's own path is shortened
// again at `resolution`, and failing that the planner's own path itself (checked motion by
// motion at `step`) is re-validated.
std::optional<PlanFailure> searchPath(const CallContext& call, const ob::ProblemDefinitionPtr& pdef,
                                      double step, const Seeds& seeds, og::PathGeometric& path,
                                      std::string& how, double& simplify_time_s) {
  call.validator.setStep(step);
  struct FineOnExit {
    const CallContext& call;
    ~FineOnExit() { call.validator.setStep(call.settings.resolution); }
  } fine_on_exit{call};
  pdef->clearSolutionPaths();
  {
    const ob::PlannerPtr planner = makePlanner(call.settings.planner, call.si, seeds.planner);
    // LazyPRM (1.5.2) frees its roadmap's states in clear(), not in its destructor.
    const ClearOnExit clear_on_exit{planner};
    if (auto failure = solve(call, *planner, pdef)) return failure;
    path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  }
  // Everything from here on is simplification and the re-checks of its result.
  struct AddTimeOnExit {
    double& total;
    std::chrono::steady_clock::time_point since = std::chrono::steady_clock::now();
    ~AddTimeOnExit() {
      total += std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    }
  } simplifying{simplify_time_s};
  if (!call.settings.simplify) {
    call.validator.setStep(call.settings.resolution);
    return revalidate(call, path, how);
  }
  const og::PathGeometric found = path;
  shorten(call, path, seeds, kBaseShortcutAttempts);
  call.validator.setStep(call.settings.resolution);
  long bad = recheck(call, path);
  if (bad < 0) return std::nullopt;
  const std::string first_failure = "the simplified path failed re-validation on segment " +
                                    std::to_string(bad) + " of " +
                                    std::to_string(path.getStateCount() - 1);
  if (step > call.settings.resolution) {
    path = found;
    // Fewer random base shortcuts: at `resolution` each costs about five times as much.
    shorten(call, path, seeds, kBaseShortcutAttempts / 3);
    bad = recheck(call, path);
    if (bad < 0) {
      how += " (simplified again at resolution: " + first_failure + ")";
      return std::nullopt;
    }
  }
  path = found;
  bad = recheck(call, path);
  if (bad < 0) {
    how += " (unsimplified: " + first_failure + ")";
    return std::nullopt;
  }
  return revalidationFailure(call, path, bad, how);
}

// The path as group values, continuous from `start`.
std::vector<Eigen::VectorXd> groupPath(const GroupSpace& group_space, const og::PathGeometric& path,
                                       const Eigen::VectorXd& start, const Eigen::VectorXd& goal) {
  std::vector<Eigen::VectorXd> wrapped(path.getStateCount());
  for (std::size_t k = 0; k < wrapped.size(); ++k)
    group_space.fromState(path.getState(k), wrapped[k]);
  std::vector<Eigen::VectorXd> values = group_space.unwrap(wrapped, start);
  // OMPL ends at a copy of the goal state: exact for linear variables; an angle may end a
  // whole number of turns away from the requested value, which is kept.
  Eigen::VectorXd& last = values.back();
  for (Eigen::Index i = 0; i < goal.size(); ++i) {
    const double turns = std::round((last[i] - goal[i]) / (2.0 * kPi));
    last[i] = goal[i] + turns * 2.0 * kPi;
  }
  return values;
}

}  // namespace

OmplMotionPlanner::OmplMotionPlanner(OmplSettings settings)
    : settings_(std::move(settings)), base_settings_(settings_), call_seeds_(settings_.seed) {
  if (settings_.base_resolution) base_settings_.resolution = *settings_.base_resolution;
}

MotionPlanResult OmplMotionPlanner::plan(const MotionRequest& request, CollisionWorld& world,
                                         Deadline deadline) {
  const auto started = std::chrono::steady_clock::now();
  // Drawn before anything can fail, so that the k-th call always gets the k-th seed.
  Rng call_rng(call_seeds_.next());
  MotionPlanResult result;
  std::atomic<std::size_t> checked{0};
  const auto finish = [&](MotionStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.states_checked = checked;
    result.planning_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
  };
  const auto fail = [&](PlanFailure& failure) {
    return finish(failure.status, std::move(failure.message));
  };

  try {
    const RobotModel& model = request.start_state.model();
    const JointGroup& group = model.group(request.group);
    const Eigen::VectorXd start = request.start_state.groupPositions(group);
    const Eigen::VectorXd& goal = request.goal;
    const auto n = static_cast<Eigen::Index>(group.variables.size());
    if (goal.size() != n) {
      return finish(MotionStatus::InvalidGoal, "goal has " + std::to_string(goal.size()) +
                                                   " values but group '" + group.name + "' has " +
                                                   std::to_string(n) + " variables");
    }

    auto sampler_seeds = std::make_shared<Rng>(call_rng.fork(1));
    GroupSpace group_space(model, group, start, goal, settings_, sampler_seeds);
    // A planar base is checked at its own step when one is set (base_resolution).
    const OmplSettings& settings = group_space.isPlanarBase() ? base_settings_ : settings_;
    auto si = std::make_shared<ob::SpaceInformation>(group_space.space());
    auto checker = std::make_shared<WorldValidityChecker>(si, group_space, group,
                                                          request.start_state, world, checked);
    si->setStateValidityChecker(checker);
    // The validator lives in `si`, as the checker does.
    auto validator = std::make_shared<StepMotionValidator>(
        si, group_space, settings.resolution,
        [raw = checker.get()](const Eigen::MatrixXd& columns) {
          return raw->firstInvalid(columns);
        });
    si->setMotionValidator(validator);
    // What OMPL itself still steps by (PathGeometric::interpolate() without a count, which
    // the plugin does not call): about the same step on the longest component.
    const double extent = group_space.space()->getMaximumExtent();
    si->setStateValidityCheckingResolution(std::min(1.0, settings.resolution / extent));
    si->setup();

    const bool base_shortcuts = settings.base_shortcuts && group_space.isPlanarBase();
    const CallContext call{
        settings, si, *validator, base_shortcuts, checked, deadline, "group '" + group.name + "'"};
    if (auto failure = checkEndpoints(call, group_space, *checker, start, goal, result.collisions))
      return fail(*failure);

    ob::ScopedState<> start_state(si), goal_state(si);
    group_space.toState(start, start_state.get());
    group_space.toState(goal, goal_state.get());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start_state, goal_state);

    const std::uint_fast32_t planner_seed = seed32(call_rng);
    const std::uint_fast32_t simplifier_seed = seed32(call_rng);
    og::PathGeometric path(si);
    std::string how = settings.planner;
    std::optional<og::PathGeometric> direct;
    if (settings.direct_first && si->checkMotion(start_state.get(), goal_state.get())) {
      direct = og::PathGeometric(si, start_state.get(), goal_state.get());
      how = "direct motion";
    } else if (settings.direct_first && call.base_shortcuts) {
      // A base that cannot turn while it drives may still turn before or after.
      direct = connectBase(si, start_state.get(), goal_state.get());
      if (direct) how = "direct base motion (drive and turn)";
    }
    if (direct) {
      // A free direct motion (checked at `resolution`): no search, nothing to simplify.
      path = *direct;
      if (auto failure = revalidate(call, path, how)) return fail(*failure);
    } else {
      const Seeds seeds{planner_seed, simplifier_seed};
      const double coarse = std::max(settings.resolution, settings.search_resolution);
      auto failure = searchPath(call, pdef, coarse, seeds, path, how, result.simplify_time_s);
      if (failure && failure->revalidation && coarse > settings.resolution) {
        // The coarse search stepped over an obstacle that the final check found: search
        // again at the final step, which costs more but gives the same answer every run.
        const std::string coarse_failure = failure->message;
        how = settings.planner;
        failure =
            searchPath(call, pdef, settings.resolution, seeds, path, how, result.simplify_time_s);
        const std::string again = "searched again at resolution after " + coarse_failure;
        if (failure)
          failure->message = again + "; then " + failure->message;
        else
          how += " (" + again + ")";
      }
      if (failure) return fail(*failure);
    }

    result.path = groupPath(group_space, path, start, goal);
    return finish(MotionStatus::Solved, how + " in " + group_space.description() + ": " +
                                            std::to_string(result.path.size()) + " waypoints");
  } catch (const std::exception& e) {
    result.path.clear();
    return finish(MotionStatus::Error, std::string("ompl: ") + e.what());
  }
}

}  // namespace refinery::detail
