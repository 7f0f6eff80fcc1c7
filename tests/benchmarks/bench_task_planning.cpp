// Task-planning benchmarks: the FF search (default options, grounding included) on the
// IPC problems in $REFINERY_SHARED_DATA/pddl, one benchmark per problem, with counters for
// expansions, evaluations, plan length and cost. Problems that FF does not solve within
// 10 s on the reference machine (docs/task-planning.md) are not registered. Without
// REFINERY_SHARED_DATA nothing is registered. tests/benchmarks/bench_task_planning.sh
// measures the same through `refinery plan` (whole process).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "ff_task/ff_search.h"
#include "refinery/pddl/task.h"

namespace {

namespace fs = std::filesystem;

void planProblem(benchmark::State& state, const fs::path& domain, const fs::path& problem) {
  const refinery::pddl::Task task = refinery::pddl::Task::fromFiles(domain, problem);
  refinery::TaskPlanResult result;
  for (auto _ : state) {
    result =
        refinery::pddl::ffSearch(task, refinery::pddl::FfOptions{}, refinery::Deadline::in(10.0));
    benchmark::DoNotOptimize(result.plan.data());
  }
  state.counters["solved"] = result.solved() ? 1.0 : 0.0;
  state.counters["expanded"] = static_cast<double>(result.stats.expanded);
  state.counters["evaluated"] = static_cast<double>(result.stats.evaluated);
  state.counters["plan_length"] = static_cast<double>(result.plan.size());
  state.counters["cost"] = result.cost;
}

bool registerAll() {
  const char* data = std::getenv("REFINERY_SHARED_DATA");
  if (data == nullptr || *data == '\0') return false;
  const fs::path root = fs::path(data) / "pddl";
  if (!fs::is_directory(root)) return false;
  const std::set<std::string> too_slow{"floortile/p04", "floortile/p05", "floortile/p06",
                                       "floortile/p07", "floortile/p08", "visitall/p03",
                                       "visitall/p04",  "visitall/p05",  "visitall/p06",
                                       "visitall/p07",  "visitall/p08"};
  std::set<fs::path> domains;
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory() && entry.path().filename() != "snake") domains.insert(entry.path());
  for (const auto& dir : domains) {
    std::set<fs::path> problems;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.size() > 1 && name[0] == 'p' && entry.path().extension() == ".pddl")
        problems.insert(entry.path());
    }
    for (const auto& problem : problems) {
      const std::string id = dir.filename().string() + "/" + problem.stem().string();
      if (too_slow.count(id) != 0) continue;
      benchmark::RegisterBenchmark(("BM_FfPlan/" + id).c_str(), planProblem, dir / "domain.pddl",
                                   problem)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  }
  return true;
}

const bool registered = registerAll();

}  // namespace
