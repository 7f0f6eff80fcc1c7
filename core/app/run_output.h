#pragma once
// JSON and text renderings of a run, shared by `run` (and later `bench`).

#include <ostream>

#include <nlohmann/json.hpp>

#include "refinery/pipeline.h"

namespace refinery::cli {

nlohmann::json statsJson(const RefinementStats& stats);
/// Everything `refinery run --json` writes, except `validated`.
nlohmann::json runJson(const RunOutcome& outcome, std::uint64_t seed);
/// A few lines for people: status, plan, the final refinement's counters.
void printRun(std::ostream& out, const RunOutcome& outcome);

}  // namespace refinery::cli
