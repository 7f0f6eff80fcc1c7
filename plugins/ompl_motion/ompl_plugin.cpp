// Registers the "ompl" MotionPlanner. Settings (all optional; strict: any other key is a
// ConfigError listing these):
//
//   planner: RRTConnect    one of RRTConnect, RRT, RRTstar, BiTRRT, TRRT, LazyRRT, BiEST,
//                          EST, PRM, PRMstar, LazyPRM, LazyPRMstar. The projection-based
//                          planners (KPIECE1, BKPIECE1, LBKPIECE1, ProjEST, SBL, pSBL, PDST,
//                          STRIDE) are refused: with OMPL 1.5.2 and Eigen 3.4 they abort.
//   planner_params: {}     OMPL parameters of that planner by name, e.g. {range: 0.5}; each
//                          is checked against the planner's ParamSet when the plugin is made.
//   time_limit: 1.0        seconds of search per plan() call; the call's Deadline also ends it.
//   max_checks: 0          collision checks at most per search (0: no budget). A search the
//                          budget ends, ends alike on every machine, so the run stays
//                          reproducible; with a budget that binds before time_limit, the
//                          time limit is only a safety net.
//   resolution: 0.02       longest step between collision-checked states of the final path
//                          (and of a direct motion), as a Euclidean length over the group's
//                          variables: radians for joint angles (a base's heading too, i.e.
//                          as metres at 1 m from its axis), metres for prismatic joints (a
//                          base's x and y). The returned path is re-checked at this step
//                          before it counts as solved.
//   base_resolution: -     the same for a planar base group (default: `resolution`); a
//                          padding keeps a path clear between its checked states only while
//                          a step moves no point of the robot more than about twice the
//                          padding, e.g. 0.008 with a 4 mm padding.
//   search_resolution: 0.1 the same step while searching and shortening (coarser is
//                          cheaper); the path found is then re-checked at `resolution`, and
//                          if it fails, shortened again and, failing that, searched for
//                          again at `resolution`. Below `resolution` it counts as that.
//   direct_first: true     check the straight motion from start to goal first; when it is
//                          free the path is just [start, goal] and no planner runs.
//   simplify: true         shorten the path (OMPL PathSimplifier: vertex reduction, close
//                          vertex collapsing, shortcutting) ...
//   base_shortcuts: true   ... and for a planar base also try drive-and-turn connections
//                          (drive then turn, turn then drive, face the drive) directly and
//                          as shortcuts, which keeps base paths from wandering ...
//   smooth: false          ... then smooth it with B-splines (costly, many more waypoints) ...
//   simplify_time: 0       ... for at most this many seconds; 0: only the Deadline bounds it
//                          (the work is bounded anyway; a limit that bites costs reproducibility).
//   interpolate: false     hand back the path densified at the checking resolution ...
//   max_waypoints: 100     ... with at most this many waypoints (spread evenly when capped).
//   base_bounds: none      [xmin, xmax, ymin, ymax] of a planar base group (SE2);
//   base_margin: 1.0       without it: the joints' limits, else a box this many metres
//                          around start and goal (also used for unbounded prismatic joints).
//   seed: <run seed>       seed of the plugin's random streams (default: PluginContext::seed).
//   log_level: warn        OMPL's console messages: debug, info, warn, error or none. Note:
//                          OMPL keeps this level process-wide.
//
// Reproducibility: every OMPL random stream the plugin uses (planner, state samplers,
// simplifier) is seeded locally from `seed`, never through the process-global
// ompl::RNG::setSeed. With a planner that stops at its first solution (RRTConnect, RRT,
// BiTRRT, TRRT, LazyRRT, BiEST, EST, LazyPRM), searches that end by solving or by
// max_checks (not by time_limit), and simplification that is not cut short (simplify_time 0,
// the default, or one that does not bite), the same settings and seed give the same paths
// call for call. Not reproducible: PRM and PRMstar (a second thread checks for solutions
// while the roadmap grows), and the optimizing planners (RRTstar, PRMstar, LazyPRMstar), which
// refine until time_limit and so depend on the clock.
#include <ompl/util/Console.h>

#include "ompl_motion_planner.h"
#include "ompl_settings.h"
#include "refinery/sdk/register.h"

namespace {

ompl::msg::LogLevel logLevel(const std::string& name) {
  if (name == "debug") return ompl::msg::LOG_DEBUG;
  if (name == "info") return ompl::msg::LOG_INFO;
  if (name == "error") return ompl::msg::LOG_ERROR;
  if (name == "none") return ompl::msg::LOG_NONE;
  return ompl::msg::LOG_WARN;
}

class OmplMotionPlannerFactory : public refinery::MotionPlannerFactory {
 public:
  std::unique_ptr<refinery::MotionPlanner> create(
      const std::string& /*name*/, const YAML::Node& config,
      const refinery::PluginContext& context) const override {
    refinery::detail::OmplSettings settings = refinery::detail::parseOmplSettings(config, context);
    ompl::msg::setLogLevel(logLevel(settings.log_level));
    return std::make_unique<refinery::detail::OmplMotionPlanner>(std::move(settings));
  }
  std::string description() const override {
    return "OMPL 1.5 geometric planners (RRTConnect default) on a group's joint space or SE2 base";
  }
};

}  // namespace

REFINERY_REGISTER_MOTION_PLANNER(OmplMotionPlannerFactory, "ompl")
