// OMPL motion planning on pr2_lite at the paper's table (tests/motion/motion_worlds.h): the
// right arm reaching over the table around a wall, and the base driving around the table,
// with the "bullet" and the "fcl" collision plugin. One iteration is one plan() call with
// the plugin's default settings (RRTConnect, search_resolution 0.1, resolution 0.02,
// simplify, base_shortcuts) and a 5 s limit; the planner instance lives across iterations,
// so each call draws new seeds.
//
// Counters (per call, averaged): plan_ms (MotionPlanResult::planning_time_s, which includes
// simplification and the dense re-validation), states_checked, waypoints, success (fraction
// of calls that returned Solved), and for the base xy_m (metres driven in x, y).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "motion/motion_worlds.h"

namespace refinery::test {
namespace {

void runPlans(benchmark::State& state, const std::string& group, const RobotState& start,
              const Eigen::VectorXd& goal, CollisionWorld& world, const std::string& settings) {
  auto planner = makeOmpl(settings, 1);
  double plan_s = 0.0, checked = 0.0, waypoints = 0.0, solved = 0.0, xy = 0.0;
  for (auto _ : state) {
    const MotionPlanResult result = planner->plan({group, start, goal}, world, Deadline::never());
    benchmark::DoNotOptimize(result.path.data());
    plan_s += result.planning_time_s;
    checked += static_cast<double>(result.states_checked);
    waypoints += static_cast<double>(result.path.size());
    solved += result.solved() ? 1.0 : 0.0;
    for (std::size_t k = 0; group == "base" && k + 1 < result.path.size(); ++k)
      xy += (result.path[k + 1].head<2>() - result.path[k].head<2>()).norm();
  }
  const auto avg = benchmark::Counter::kAvgIterations;
  state.counters["plan_ms"] = benchmark::Counter(1e3 * plan_s, avg);
  state.counters["states_checked"] = benchmark::Counter(checked, avg);
  state.counters["waypoints"] = benchmark::Counter(waypoints, avg);
  state.counters["success"] = benchmark::Counter(solved, avg);
  if (group == "base") state.counters["xy_m"] = benchmark::Counter(xy, avg);
}

void BM_OmplPr2ArmReachOverTable(benchmark::State& state, const std::string& plugin) {
  const Pr2TableReach problem = Pr2TableReach::make();
  auto world = problem.world(plugin);
  runPlans(state, "right_arm", problem.start, problem.goal, *world, "{time_limit: 5}");
}

// The same reach without simplification: what the search alone costs.
void BM_OmplPr2ArmReachUnsimplified(benchmark::State& state, const std::string& plugin) {
  const Pr2TableReach problem = Pr2TableReach::make();
  auto world = problem.world(plugin);
  runPlans(state, "right_arm", problem.start, problem.goal, *world,
           "{time_limit: 5, simplify: false}");
}

void BM_OmplPr2BaseAroundTable(benchmark::State& state, const std::string& plugin) {
  const Pr2TableReach problem = Pr2TableReach::make();
  RobotState start = problem.start;
  for (const auto& [name, value] : problem.robot->groupState("arms", "tucked"))
    start.setPosition(name, value);
  auto world = problem.world(plugin);
  runPlans(state, "base", start, Eigen::Vector3d(2.1, 0.0, 3.14159265358979323846), *world,
           "{time_limit: 5, base_bounds: [-1.5, 3.5, -2.5, 2.5]}");
}

// The fixed cost of a call: a 0.1 rad move of the right arm in free space above the table
// (space, planner and problem set up per call; the search connects at once).
void BM_OmplPr2ShortFreeMove(benchmark::State& state, const std::string& plugin) {
  const Pr2TableReach problem = Pr2TableReach::make();
  auto world = problem.world(plugin);
  const Eigen::VectorXd start = problem.start.groupPositions(problem.robot->group("right_arm"));
  const Eigen::VectorXd goal = start + Eigen::VectorXd::Constant(7, 0.1 / std::sqrt(7.0));
  runPlans(state, "right_arm", problem.start, goal, *world, "{time_limit: 5}");
}

BENCHMARK_CAPTURE(BM_OmplPr2ShortFreeMove, bullet, std::string("bullet"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200);
BENCHMARK_CAPTURE(BM_OmplPr2ArmReachOverTable, bullet, std::string("bullet"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_OmplPr2ArmReachOverTable, fcl, std::string("fcl"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_OmplPr2ArmReachUnsimplified, bullet, std::string("bullet"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_OmplPr2BaseAroundTable, bullet, std::string("bullet"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);
BENCHMARK_CAPTURE(BM_OmplPr2BaseAroundTable, fcl, std::string("fcl"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(30);

}  // namespace
}  // namespace refinery::test
