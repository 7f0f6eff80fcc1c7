#include "bench/bench_ompl_log.h"

#include <sstream>

#include <nlohmann/json.hpp>

#include "refinery/atomic_file.h"
#include "refinery/version.h"

namespace refinery::app {

namespace {

/// The shortest text that reads back as `value` (as runs.jsonl writes it).
std::string number(double value) {
  return nlohmann::json(value).dump();
}

/// OMPL's reader splits its header lines at spaces and takes one token as the value.
std::string oneToken(std::string text) {
  for (char& c : text) {
    if (c == ' ' || c == '\t') c = '_';
  }
  return text.empty() ? "-" : text;
}

}  // namespace

std::string benchOmplLog(const BenchConfig& config, const BenchScenario& scenario,
                         const std::vector<BenchRunRecord>& runs, const BenchOmplLogInfo& info) {
  std::ostringstream log;
  log << "Refinery version " << REFINERY_VERSION_STRING << "\n"
      << "Experiment " << oneToken(config.file.stem().string() + "_" + scenario.fileStem()) << "\n"
      << "Running on " << oneToken(info.hostname) << "\n"
      << "Starting at " << info.date << "\n"
      << "<<<|\n"
      << "refinery bench " << info.config << (config.quick_mode ? " --quick" : "") << ": "
      << scenario.label() << ", " << config.environments << " environments\n"
      << "|>>>\n"
      << "<<<|\n"
      << "|>>>\n"
      << config.seed << " is the random seed\n"
      << 0 << " seconds per run\n"  // each run config sets its own limits
      << 0 << " MB per run\n"
      << config.environments << " runs per planner\n"
      << number(info.total_time_s) << " seconds spent to collect the data\n"
      << "0 enum types\n"
      << config.systems.size() << " planners\n";
  for (std::size_t s = 0; s < config.systems.size(); ++s) {
    const BenchSystem& system = config.systems[s];
    std::vector<const BenchRunRecord*> mine;
    for (const BenchRunRecord& run : runs) {
      if (run.system_index == s && run.scenario == scenario && run.ran()) mine.push_back(&run);
    }
    log << system.name << "\n"
        << "1 common properties\n"
        << "config = " << config.systemConfigPath(system, scenario).filename().string()
        << (system.train ? " (trained per batch)" : "") << "\n"
        << "8 properties for each run\n"
        << "time REAL\nsolved BOOLEAN\nmp_calls INTEGER\nmp_time REAL\ntask_plans INTEGER\n"
        << "straight_checks INTEGER\ncollision_checks INTEGER\nenvironment INTEGER\n"
        << mine.size() << " runs\n";
    for (const BenchRunRecord* run : mine) {
      log << number(run->wall_time_s) << "; " << (run->solved ? 1 : 0) << "; " << run->mp_calls
          << "; " << number(run->mp_time_s) << "; " << run->task_plans << "; "
          << run->straight_checks << "; " << run->collision_checks << "; " << run->environment
          << "; \n";
    }
    log << ".\n";
  }
  return log.str();
}

void writeBenchOmplLogs(const std::filesystem::path& dir, const BenchConfig& config,
                        const std::vector<BenchRunRecord>& runs, const BenchOmplLogInfo& info) {
  std::filesystem::create_directories(dir);
  for (const BenchScenario& scenario : config.scenarios) {
    writeFileAtomically(dir / (scenario.fileStem() + ".log"),
                        benchOmplLog(config, scenario, runs, info));
  }
}

}  // namespace refinery::app
