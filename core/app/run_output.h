#pragma once
// JSON and text renderings of a run, shared by `run` (and later `bench`).

#include <ostream>

#include <nlohmann/json.hpp>

#include "refinery/path_length.h"
#include "refinery/pipeline.h"

namespace refinery::cli {

nlohmann::json statsJson(const RefinementStats& stats);
/// length, length_unit, straight_line, length_ratio (null for a loop), rotation (bases).
nlohmann::json pathLengthJson(const PathLength& path);
/// Everything `refinery run --json` writes, except `validated`.
nlohmann::json runJson(const RunOutcome& outcome, std::uint64_t seed);
/// A few lines for people: status, plan, the final refinement's counters.
void printRun(std::ostream& out, const RunOutcome& outcome);

}  // namespace refinery::cli
