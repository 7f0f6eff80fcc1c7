// Every supported IPC benchmark problem in $REFINERY_SHARED_DATA/pddl that FF solves in
// about two seconds on the reference machine is solved, and its plan passes the (lifted,
// independent) validator. The problems left out are listed in kSlow with the reason;
// docs/task-planning.md has the measured numbers.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "../support/test_support.h"
#include "ff_task/ff_search.h"
#include "ff_task/grounding.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"

namespace refinery::pddl {
namespace {

struct Benchmark {
  std::string domain;
  std::string problem;
};

const std::vector<std::string>& domains() {
  static const std::vector<std::string> names{
      "gripper",   "gripper-typed", "blocksworld",       "logistics",    "depots",
      "rovers",    "satellite",     "miconic-strips",    "elevators08",  "visitall",
      "floortile", "mprime",        "miconic-simpleadl", "assembly-adl", "snake"};
  return names;
}

/// Problems not in the suite: FF needs more than a couple of seconds (or does not solve
/// them within 10 s). snake/p01 is in: h_FF solves it in 0.2 s once it sees negative
/// preconditions (FfOptions::negated_atoms), and not within 10 s without.
const std::set<std::string>& slow() {
  static const std::set<std::string> names{
      "floortile/p03", "floortile/p04", "floortile/p05", "floortile/p06", "floortile/p07",
      "floortile/p08", "visitall/p03",  "visitall/p04",  "visitall/p05",  "visitall/p06",
      "visitall/p07",  "visitall/p08",  "snake/p02",     "snake/p03",     "snake/p04",
      "snake/p05",     "snake/p06"};
  return names;
}

std::vector<Benchmark> benchmarks() {
  std::vector<Benchmark> out;
  for (const auto& d : domains())
    for (int i = 1; i <= (d == "snake" ? 6 : 8); ++i) {
      const std::string p = "p0" + std::to_string(i);
      if (slow().count(d + "/" + p) == 0) out.push_back({d, p});
    }
  return out;
}

/// A second simulation, on the grounded task: every step must match an applicable ground
/// operator and the last state must satisfy the ground goal. Empty when it does.
std::string simulateGround(const GroundTask& g, const std::vector<PlanStep>& plan) {
  State state = initialState(g);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const GroundOperator* match = nullptr;
    for (const auto& op : g.operators)
      if (!op.goal_operator && op.name == plan[i].action && op.args == plan[i].arguments &&
          holds(op.precondition, state)) {
        match = &op;
        break;
      }
    if (match == nullptr) return "step " + std::to_string(i) + " has no applicable ground operator";
    state = pddl::apply(*match, state);
  }
  // A disjunctive goal is met when one of its goal operators is applicable.
  for (const auto& op : g.operators)
    if (op.goal_operator && holds(op.precondition, state)) return {};
  return holds(g.goal, state) ? std::string() : "the ground goal does not hold";
}

class IpcBenchmark : public ::testing::TestWithParam<Benchmark> {};

TEST_P(IpcBenchmark, SolvedAndValid) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto dir = test::sharedDataDir() / "pddl" / GetParam().domain;
  const Task task = Task::fromFiles(dir / "domain.pddl", dir / (GetParam().problem + ".pddl"));
  const TaskPlanResult result = ffSearch(task, FfOptions{}, Deadline::in(20.0));
  ASSERT_EQ(result.status, TaskPlanStatus::Solved) << result.message;
  const PlanValidation check = validatePlan(task, result.plan);
  EXPECT_TRUE(check.valid) << check.message;
  EXPECT_DOUBLE_EQ(check.cost, result.cost);
  EXPECT_GT(result.stats.evaluated, 0u);
  EXPECT_EQ(simulateGround(ground(task), result.plan), "");
}

INSTANTIATE_TEST_SUITE_P(Ipc, IpcBenchmark, ::testing::ValuesIn(benchmarks()),
                         [](const ::testing::TestParamInfo<Benchmark>& info) {
                           std::string name = info.param.domain + "_" + info.param.problem;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(IpcBenchmarkData, EveryDomainParses) {
  REFINERY_REQUIRE_SHARED_DATA();
  for (const auto& d : domains()) {
    const auto dir = test::sharedDataDir() / "pddl" / d;
    EXPECT_NO_THROW(Task::fromFiles(dir / "domain.pddl", dir / "p01.pddl")) << d;
  }
}

}  // namespace
}  // namespace refinery::pddl
