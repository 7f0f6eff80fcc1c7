// Kinematics micro-benchmarks on pr2_lite: forward kinematics of the whole robot, the
// Jacobian of a tool frame, and IK of an arm on random reachable poses (FK of random valid
// configurations), with counters for microseconds per solve and the success rate.
#include <benchmark/benchmark.h>

#include <chrono>

#include "refinery/inverse_kinematics.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"

namespace {

std::shared_ptr<const refinery::RobotModel> pr2Lite() {
  return refinery::RobotModel::load(std::string(REFINERY_SOURCE_DIR) +
                                    "/examples/models/pr2_lite/pr2_lite.urdf");
}

Eigen::VectorXd randomConfig(const refinery::RobotModel& model, refinery::Rng& rng) {
  Eigen::VectorXd q(model.variableCount());
  for (int v = 0; v < model.variableCount(); ++v) {
    const auto& l = model.variableLimits()[static_cast<std::size_t>(v)];
    q[v] = rng.uniform(l.lower, l.upper);
  }
  return q;
}

void BM_ForwardKinematicsPr2Lite(benchmark::State& state) {
  const auto model = pr2Lite();
  refinery::Rng rng(1);
  std::vector<Eigen::VectorXd> configs;
  for (int i = 0; i < 256; ++i) configs.push_back(randomConfig(*model, rng));
  std::vector<refinery::Pose> poses;
  std::size_t i = 0;
  for (auto _ : state) {
    model->forwardKinematics(configs[i++ % configs.size()], poses);
    benchmark::DoNotOptimize(poses.data());
  }
  state.counters["links"] = static_cast<double>(model->links().size());
}
BENCHMARK(BM_ForwardKinematicsPr2Lite);

void BM_JacobianPr2LiteTool(benchmark::State& state) {
  const auto model = pr2Lite();
  refinery::Rng rng(2);
  const Eigen::VectorXd q = randomConfig(*model, rng);
  const int tool = model->linkIndex("l_gripper_tool_frame");
  for (auto _ : state) benchmark::DoNotOptimize(model->jacobian(q, tool));
}
BENCHMARK(BM_JacobianPr2LiteTool);

// One iteration = one IK solve of a fresh random reachable pose, seeded at the default state.
void BM_IkPr2LiteArm(benchmark::State& state, const char* group) {
  const auto model = pr2Lite();
  const refinery::IkSolver solver(model, group);
  refinery::Rng rng(3);
  const Eigen::VectorXd seed = model->defaultPositions();
  const auto& variables = model->group(group).variables;
  double solved = 0;
  double solves = 0;
  double iterations = 0;
  double seconds = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Eigen::VectorXd truth = seed;
    for (int v : variables) {
      const auto& l = model->variableLimits()[static_cast<std::size_t>(v)];
      truth[v] = rng.uniform(l.lower, l.upper);
    }
    const refinery::Pose target = solver.tipPose(truth);
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    const refinery::IkResult result = solver.solve(target, seed, rng);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    solves += 1;
    solved += result.solved() ? 1 : 0;
    iterations += result.iterations;
  }
  state.counters["us_per_solve"] = 1e6 * seconds / solves;
  state.counters["success_rate"] = solved / solves;
  state.counters["iterations"] = iterations / solves;
  state.counters["solves"] = solves;
}
BENCHMARK_CAPTURE(BM_IkPr2LiteArm, left_arm, "left_arm")
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_IkPr2LiteArm, right_arm, "right_arm")
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
