#include "run_problem.h"

#include <vector>

#include "pictures/replay/replay_page.h"
#include "pictures/svg_render.h"
#include "refinery/arms.h"

namespace refinery::app {

/// Passes each event to the recorder (when the replay wants it) and the caller's observer.
class ProblemRun::Observers final : public RefinementObserver {
 public:
  explicit Observers(std::vector<RefinementObserver*> each) : each_(std::move(each)) {}
  void onStart(const RefinementProblem& problem) override {
    for (RefinementObserver* o : each_) o->onStart(problem);
  }
  void onSample(int param, bool ik_feasible) override {
    for (RefinementObserver* o : each_) o->onSample(param, ik_feasible);
  }
  void onMotion(std::size_t op, const StepOutcome& outcome) override {
    for (RefinementObserver* o : each_) o->onMotion(op, outcome);
  }
  void onStep(std::size_t op, const StepOutcome& outcome) override {
    for (RefinementObserver* o : each_) o->onStep(op, outcome);
  }
  void onResample(int param) override {
    for (RefinementObserver* o : each_) o->onResample(param);
  }

 private:
  std::vector<RefinementObserver*> each_;
};

ProblemRun::ProblemRun(const RunConfig& config, PluginLoader& loader, const RunRequest& request,
                       const Deadline& deadline)
    : request_(request), pipeline_(config, loader), seed_(request.seed.value_or(config.seed)) {
  problem_ = pipeline_.problem(seed_);
  std::vector<RefinementObserver*> each{&failures_};
  if (request.record_samples) each.push_back(&recorder_);
  if (request.observer) each.push_back(request.observer);
  Observers observers(std::move(each));
  outcome_ = pipeline_.run(*problem_, seed_, deadline, &observers);
  json_ = runJson(outcome_, seed_);
  json_["failures"] = failures_.json();
  if (!request.validate_with.empty()) {
    validation_ = validateRun(pipeline_, *problem_, outcome_, request.validate_with);
    addValidationJson(json_, request.validate_with, *validation_);
  }
}

ProblemRun::~ProblemRun() = default;

std::string ProblemRun::subtitle() const {
  const std::string description = problem_->description();
  return (description.empty() ? "" : description + "  \xc2\xb7  ") + request_.config_label +
         "  \xc2\xb7  run seed " + std::to_string(seed_);
}

std::string ProblemRun::replayHtml() {
  return renderRunReplay(pipeline_, *problem_, outcome_, seed_,
                         request_.record_samples ? &recorder_ : nullptr, subtitle());
}

std::string ProblemRun::svg() {
  SvgRenderOptions options =
      svgOptionsFor(pictureHintsOf(problem_->pddlProblem(), *problem_->scene()));
  options.subtitle = subtitle();
  return renderRunSvg(outcome_, *pipeline_.robot(), findArms(*pipeline_.robot()), options);
}

}  // namespace refinery::app
