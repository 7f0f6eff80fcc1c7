// The `stack` domain: objects put on top of other objects, e.g. a tower of three blocks.
// Its PDDL, problem reader and goal are its own; the operators (grasp, putdown, `stack` as
// a putdown onto an object, base motion), reach, validation and the failure facts are the
// manipulation library's (plugins/manipulation), as for the pick_place domain.
#include <cstdio>

#include "manipulation/manipulation_domain.h"
#include "refinery/sdk/register.h"
#include "stack/stack_problem.h"

namespace refinery {

extern const char* const kStackPddl;           // stack.pddl, built in (CMakeLists.txt)
extern const char* const kStackFixedBasePddl;  // stack_fixed_base.pddl

namespace {

class StackTask final : public ManipulationTask {
 public:
  StackTask(StackProblem problem, std::shared_ptr<const RobotModel> robot,
            std::vector<ArmInfo> arms)
      : ManipulationTask(problem.base, std::move(robot), std::move(arms)),
        on_(std::move(problem.on)) {}

  pddl::Problem pddlProblem() const override {
    return stackPddlProblem(StackProblem{problem_, on_}, arms_);
  }
  std::vector<std::string> explainNoPlan(const std::vector<std::string>& unreachable_goals,
                                         const std::vector<std::string>& facts) const override {
    std::vector<std::string> lines = ManipulationTask::explainNoPlan(unreachable_goals, facts);
    const Scene& scene = *problem_.scene;
    for (const auto& [top, below] : on_) {
      const double wide = horizontalRadius(scene.body(top));
      const double narrow = horizontalRadius(scene.body(below));
      if (wide > narrow + 1e-3) {
        lines.push_back("(on " + top + " " + below + "): " + top + " (radius " + metres(wide) +
                        ") is wider than " + below + " (radius " + metres(narrow) +
                        "), and nothing goes onto a narrower object");
      }
    }
    return lines;
  }

 private:
  std::vector<std::pair<std::string, std::vector<std::string>>> goalAtoms() const override {
    auto atoms = ManipulationTask::goalAtoms();
    for (const auto& [top, below] : on_)
      atoms.push_back({"(on " + top + " " + below + ")", {top, below}});
    return atoms;
  }
  static std::string metres(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f m", value);
    return text;
  }

  std::vector<std::pair<std::string, std::string>> on_;
};

class StackDomain final : public ManipulationDomain {
 public:
  StackDomain(const YAML::Node& settings, const PluginContext& context)
      : ManipulationDomain(settings, context,
                           BuiltinPddl{kStackPddl, "stack.pddl (built in)", kStackFixedBasePddl,
                                       "stack_fixed_base.pddl (built in)"},
                           ActionOperators{{"move-base", OperatorKind::MoveBase},
                                           {"grasp", OperatorKind::Grasp},
                                           {"putdown", OperatorKind::PutdownInRegion},
                                           {"stack", OperatorKind::PutdownOnObject}}) {}

  std::unique_ptr<DomainProblem> makeProblem(const ProblemSource& source,
                                             CollisionWorld& world) const override {
    StackProblem problem =
        stackProblemFromConfig(source.settings, source.config_file, source.config_dir.string(),
                               source.seed, generatorRobot());
    decideReachOf(problem.base, source, world);
    return std::make_unique<StackTask>(std::move(problem), robot_, arms_);
  }
};

class StackDomainFactory final : public DomainFactory {
 public:
  std::string description() const override {
    return "stacking: objects onto objects, goals of (on a b), e.g. a tower (the manipulation "
           "operators)";
  }
  std::unique_ptr<Domain> create(const std::string& /*name*/, const YAML::Node& config,
                                 const PluginContext& context) const override {
    return std::make_unique<StackDomain>(config, context);
  }
};

}  // namespace
}  // namespace refinery

using refinery::StackDomainFactory;
REFINERY_REGISTER_DOMAIN(StackDomainFactory, "stack")
