#pragma once
/// @file
/// The learned densities the browser replay can lay on the table: for each parameter type
/// of the run's first symbolic plan that a learned sampler serves, q(x) on a grid over the
/// parameter's bounds, in the same context `refinery plot-sampler` draws (every parameter
/// sampled once, as a refinement starts).

#include <cstdint>

#include <nlohmann/json.hpp>

#include "refinery/deadline.h"
#include "refinery/pipeline.h"

namespace refinery::app::detail::replay {

/// [{"type", "parameter", "target", "role", "cells": [n0, n1], "origin": [x, y, z],
///   "axis0": [...], "axis1": [...], "values": [...]}] — values row by row along axis 0,
/// max-normalised; cell (i, j) spans origin + (i + [0, 1]) / n0 * axis0 + (j + [0, 1]) / n1 *
/// axis1; z is the surface the bounds lie over. Empty when no sampler is learned or the
/// problem has no symbolic plan within `deadline`.
nlohmann::json learnedDensities(Pipeline& pipeline, const DomainProblem& problem,
                                std::uint64_t seed, Deadline deadline, int cells = 40);

}  // namespace refinery::app::detail::replay
