#include "run_output.h"

#include <cmath>

#include <fmt/format.h>

#include "refinery/scene.h"

namespace refinery::app {

nlohmann::json statsJson(const RefinementStats& s) {
  return {{"mp_calls", s.mp_calls},
          {"mp_time_s", s.mp_time_s},
          {"iterations", s.iterations},
          {"resamples", s.resamples},
          {"ik_calls", s.ik_calls},
          {"ik_failures", s.ik_failures},
          {"samples", s.samples},
          {"mp_failures", s.mp_failures},
          {"precondition_violations", s.precondition_violations},
          {"straight_checks", s.straight_checks},
          {"collision_checks", s.collision_checks}};
}

nlohmann::json pathLengthJson(const PathLength& p) {
  const double ratio = p.ratio();
  nlohmann::json out = {{"length", p.length},
                        {"length_unit", p.planar_base ? "m" : "rad"},
                        {"straight_line", p.straight},
                        // JSON has no infinity: a loop back to the start has no ratio.
                        {"length_ratio", std::isfinite(ratio) ? nlohmann::json(ratio) : nullptr}};
  if (p.planar_base) out["rotation"] = p.rotation;
  return out;
}

nlohmann::json historyJson(const std::vector<TaskPlanRecord>& history) {
  nlohmann::json out = nlohmann::json::array();
  for (const TaskPlanRecord& r : history) {
    nlohmann::json entry = {{"plan_length", r.plan_length},
                            {"facts_given", r.facts_given},
                            {"reused", r.reused},
                            {"fact_reset", r.fact_reset},
                            {"facts_forgotten", r.facts_forgotten}};
    if (!r.fact_reset) entry["refinement"] = statsJson(r.refinement);
    if (!r.failed_step.empty()) {
      entry["failed_step"] = r.failed_step;
      entry["failure"] = r.failure;
      entry["raised"] = r.raised;
    }
    out.push_back(std::move(entry));
  }
  return out;
}

nlohmann::json runJson(const RunOutcome& outcome, std::uint64_t seed) {
  nlohmann::json plan = nlohmann::json::array();
  for (const auto& step : outcome.plan) plan.push_back(step.toString());
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& p : outcome.parameters) {
    std::vector<double> values(p.value.values.data(),
                               p.value.values.data() + p.value.values.size());
    parameters[p.name] = {{"type", p.type}, {"value", values}, {"fixed", p.fixed}};
  }
  nlohmann::json trajectories = nlohmann::json::array();
  for (const auto& t : outcome.trajectories) {
    nlohmann::json waypoints = nlohmann::json::array();
    for (const auto& w : t.waypoints)
      waypoints.push_back(std::vector<double>(w.data(), w.data() + w.size()));
    nlohmann::json piece = {{"action", t.action},
                            {"phase", t.phase},
                            {"group", t.group},
                            {"joint_names", t.joint_names},
                            {"waypoints", waypoints}};
    // Seconds from the piece's start at each waypoint (trajectory_timing.h); null if untimed.
    piece["times"] = t.times;
    piece["duration"] = t.times.empty() ? nlohmann::json() : nlohmann::json(t.times.back());
    if (t.start) piece.update(pathLengthJson(pathLength(t, t.start->robot.model())));
    trajectories.push_back(std::move(piece));
  }
  return {{"solved", outcome.solved},
          {"status", toString(outcome.status)},
          {"message", outcome.message},
          {"seed", seed},
          {"plan", plan},
          {"task_plans", outcome.task_plans},
          {"fact_resets", outcome.fact_resets},
          {"wall_time_s", outcome.wall_time_s},
          {"facts", outcome.facts},
          {"final_refinement", statsJson(outcome.final_refinement)},
          {"all_refinements", statsJson(outcome.all_refinements)},
          {"parameters", parameters},
          {"history", historyJson(outcome.history)},
          {"trajectories", trajectories}};
}

void printRun(std::ostream& out, const RunOutcome& outcome) {
  out << "status: " << outcome.status
      << (outcome.message.empty() ? "" : " (" + outcome.message + ")") << "\n";
  out << "plan (" << outcome.task_plans << " symbolic plan" << (outcome.task_plans == 1 ? "" : "s");
  if (outcome.fact_resets > 0)
    out << "; the learned facts forgotten " << outcome.fact_resets << " time"
        << (outcome.fact_resets == 1 ? "" : "s");
  out << "):\n";
  for (const auto& step : outcome.plan) out << "  " << step.toString() << "\n";
  for (const auto& fact : outcome.facts) out << "learned: " << fact << "\n";
  if (!outcome.parameters.empty()) out << "parameters:\n";
  for (const auto& p : outcome.parameters) {
    std::string values;
    for (Eigen::Index i = 0; i < p.value.values.size(); ++i) {
      values += fmt::format("{}{:.3f}", i == 0 ? "" : ", ", p.value.values[i]);
    }
    out << fmt::format("  {:<22} {:<18} [{}]{}\n", p.name, p.type, values,
                       p.fixed ? " (fixed)" : "");
  }
  const auto& s = outcome.final_refinement;
  out << fmt::format(
      "final refinement: {} motion-planner calls ({:.3f} s), {} iterations, {} resamples, {} IK "
      "checks "
      "({} infeasible), {} samples\n",
      s.mp_calls, s.mp_time_s, s.iterations, s.resamples, s.ik_calls, s.ik_failures, s.samples);
  out << fmt::format("wall time: {:.3f} s\n", outcome.wall_time_s);
}

RunValidation validateRun(Pipeline& pipeline, const DomainProblem& problem,
                          const RunOutcome& outcome, const std::string& plugin) {
  RunValidation result;
  result.detail = "not solved";
  if (!outcome.solved) return result;
  YAML::Node settings(YAML::NodeType::Map);
  settings["plugin"] = plugin;
  auto world = pipeline.makeWorld(plugin, settings);
  populateCollisionWorld(outcome.initial_state->scene, *world);
  const TrajectoryValidation validation =
      pipeline.domain().validate(problem, outcome.trajectories, *world);
  result.validated = validation.valid;
  result.states_checked = validation.states_checked;
  result.detail = validation.valid
                      ? std::to_string(validation.states_checked) + " states collision-free"
                      : validation.first_failure;
  return result;
}

void addValidationJson(nlohmann::json& json, const std::string& plugin,
                       const RunValidation& validation) {
  json["validated"] = validation.validated;
  json["validated_with"] = plugin;
  json["validation"] = validation.detail;
}

}  // namespace refinery::app
