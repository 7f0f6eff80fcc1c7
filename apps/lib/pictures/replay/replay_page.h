#pragma once
/// @file
/// The browser replay of a run: one self-contained HTML file (three.js, its OrbitControls,
/// the viewer's script and the run's data all inside) that opens offline and fetches
/// nothing. `refinery run --html FILE` and `refinery bench --html` write it; docs/viewer.md
/// says what it shows and how it is tested.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "pictures/replay/replay_data.h"
#include "pictures/replay/sample_recorder.h"
#include "refinery/pipeline.h"

namespace refinery::app {

/// The page around a replayJson() document.
std::string renderReplayPage(const nlohmann::json& replay);

/// What `run` and `bench` write: the page of `outcome`, a run of `problem` by `pipeline`
/// with `seed` that `recorder` observed (null: no rejected samples). Includes the learned
/// densities of the config's learned samplers, if any.
std::string renderRunReplay(Pipeline& pipeline, const DomainProblem& problem,
                            const RunOutcome& outcome, std::uint64_t seed,
                            const SampleRecorder* recorder, const std::string& subtitle);

}  // namespace refinery::app
