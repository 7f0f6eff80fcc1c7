#pragma once
/// @file
/// What `refinery bench` writes about the trainings of its learning systems: training.csv
/// (one row per batch: time, problems, episodes, mean rewards) and training.svg (each trained
/// system's mean training curves, one row of panels per scenario).

#include <filesystem>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_record.h"

namespace refinery::app {

/// Writes both files into `out` (atomically) when `trainings` has any; returns whether it did.
bool writeBenchTraining(const std::filesystem::path& out, const BenchConfig& config,
                        const std::vector<BenchTrainingRecord>& trainings);

}  // namespace refinery::app
