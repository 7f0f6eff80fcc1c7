// The `ff` task planner: a thin wrapper around refinery::pddl::ffSearch.
#include <memory>

#include "ff_task/ff_search.h"
#include "refinery/config.h"
#include "refinery/pddl/task.h"
#include "refinery/sdk/register.h"

namespace refinery::ff {

class FfPlanner final : public TaskPlanner {
 public:
  FfPlanner(pddl::FfOptions options, double time_limit)
      : options_(options), time_limit_(time_limit) {}

  TaskPlanResult plan(const pddl::Task& task, Deadline deadline) override {
    return pddl::ffSearch(task, options_, deadline.capped(time_limit_));
  }

 private:
  pddl::FfOptions options_;
  double time_limit_;
};

/// Settings (all optional):
///   time_limit: seconds per plan() call, on top of the caller's deadline (default 0 =
///               only the caller's deadline)
///   ehc: true|false              enforced hill-climbing first (default true)
///   helpful_actions: true|false  EHC considers helpful actions only (default true)
///   fallback: true|false         greedy best-first search when EHC fails (default true)
///   ehc_plateau_limit: n         EHC fails after n expansions on one plateau; 0 = never
///                                (default 20000)
///   lazy: true|false             best-first search with lazy evaluation (default false)
///   ehc_relaxation: layered|add  EHC's relaxed plans: FF's layered graph or h_add best
///                                supporters (default layered)
///   fallback_relaxation: layered|add  the same for the best-first search (default add)
///   negated_atoms: true|false    h_FF sees negative preconditions (e.g. "nothing obstructs
///                                this grasp") through complement atoms (default true)
///   shorten_plan: true|false     rid the plan found of its detours: cycles, stretches one
///                                action does, removable actions (default true)
///   goal_agenda: true|false      reach the stages of a goal agenda the problem gives (e.g.
///                                a tower bottom up) in turn (default true)
class FfPlannerFactory final : public TaskPlannerFactory {
 public:
  std::string description() const override {
    return "FF: h_FF, enforced hill-climbing with helpful actions, greedy best-first fallback";
  }
  std::unique_ptr<TaskPlanner> create(const std::string& /*name*/, const YAML::Node& config,
                                      const PluginContext& context) const override {
    ConfigReader reader(config, context.config_file, context.key_path);
    reader.allow("plugin");
    pddl::FfOptions options;
    const double time_limit = reader.getPositive("time_limit", 0.0, true);
    options.ehc = reader.get<bool>("ehc", options.ehc);
    options.helpful_actions = reader.get<bool>("helpful_actions", options.helpful_actions);
    options.fallback = reader.get<bool>("fallback", options.fallback);
    options.ehc_plateau_limit = static_cast<std::size_t>(reader.getInt(
        "ehc_plateau_limit", static_cast<long long>(options.ehc_plateau_limit), 0, 1000000000));
    options.lazy = reader.get<bool>("lazy", options.lazy);
    options.add_supporters =
        reader.getChoice("ehc_relaxation", "layered", {"layered", "add"}) == "add";
    options.fallback_heuristic =
        reader.getChoice("fallback_relaxation", "add", {"layered", "add"}) == "add"
            ? pddl::FfOptions::Relaxation::Add
            : pddl::FfOptions::Relaxation::Layered;
    options.negated_atoms = reader.get<bool>("negated_atoms", options.negated_atoms);
    options.shorten_plan = reader.get<bool>("shorten_plan", options.shorten_plan);
    options.goal_agenda = reader.get<bool>("goal_agenda", options.goal_agenda);
    reader.finish();
    if (!options.ehc && !options.fallback)
      reader.fail("ehc and fallback cannot both be false (there would be no search)");
    return std::make_unique<FfPlanner>(options, time_limit);
  }
};

}  // namespace refinery::ff

using refinery::ff::FfPlannerFactory;
REFINERY_REGISTER_TASK_PLANNER(FfPlannerFactory, "ff")
