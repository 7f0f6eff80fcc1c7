#pragma once
// JSON and text renderings of a run, shared by `run` (and later `bench`).

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "refinery/path_length.h"
#include "refinery/pipeline.h"

namespace refinery::app {

nlohmann::json statsJson(const RefinementStats& stats);
/// length, length_unit, straight_line, length_ratio (null for a loop), rotation (bases).
nlohmann::json pathLengthJson(const PathLength& path);
/// Everything `refinery run --json` writes, except `validated`.
nlohmann::json runJson(const RunOutcome& outcome, std::uint64_t seed);
/// `run --validate-with PLUGIN`: every final trajectory of `outcome` (a run of `problem`
/// by `pipeline`) re-checked densely in a world of that collision plugin.
struct RunValidation {
  bool validated = false;
  std::string detail;  ///< "N states collision-free", the first failure, or "not solved"
  std::size_t states_checked = 0;
};
RunValidation validateRun(Pipeline& pipeline, const DomainProblem& problem,
                          const RunOutcome& outcome, const std::string& plugin);
/// Adds `validated`, `validated_with` and `validation` to a runJson() document.
void addValidationJson(nlohmann::json& json, const std::string& plugin,
                       const RunValidation& validation);
/// A few lines for people: status, plan, the final refinement's counters.
void printRun(std::ostream& out, const RunOutcome& outcome);

}  // namespace refinery::app
