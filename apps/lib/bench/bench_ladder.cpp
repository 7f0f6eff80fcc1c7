#include "bench/bench_ladder.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "refinery/error.h"

namespace refinery::app {

BenchLadder readBenchLadder(ConfigReader& ladder, const std::vector<BenchScenario>& scenarios) {
  BenchLadder out;
  const YAML::Node list = ladder.child("scenarios");
  if (!list.IsDefined() || list.IsNull()) ladder.fail("missing required key 'scenarios'");
  if (!list.IsSequence() || list.size() == 0) {
    ladder.failAt("scenarios",
                  "expected a non-empty list of the bench's scenarios, e.g. "
                  "[clutter_ladder_01, clutter_ladder_02]");
  }
  const std::string key = ladder.qualified("scenarios");
  for (const YAML::Node& item : list) {
    const BenchScenario scenario = readBenchScenario(item, ladder.file(), key);
    const std::string where = nodeLocation(ladder.file(), item) + ": " + key + ": ";
    if (std::find(scenarios.begin(), scenarios.end(), scenario) == scenarios.end()) {
      std::string known;
      for (const BenchScenario& s : scenarios) known += (known.empty() ? "" : ", ") + s.text();
      throw ConfigError(where + "'" + scenario.text() + "' is not one of the bench's scenarios (" +
                        known + ")");
    }
    if (std::find(out.scenarios.begin(), out.scenarios.end(), scenario) != out.scenarios.end())
      throw ConfigError(where + "'" + scenario.text() + "' is listed twice");
    out.scenarios.push_back(scenario);
  }
  if (!ladder.has("x")) ladder.fail("missing required key 'x' (one number per scenario)");
  out.x = ladder.require<std::vector<double>>("x");
  if (out.x.size() != out.scenarios.size()) {
    ladder.failAt("x", "has " + std::to_string(out.x.size()) + " values for " +
                           std::to_string(out.scenarios.size()) +
                           " scenarios: one x per scenario, in the same order");
  }
  out.label = ladder.get<std::string>("label", out.label);
  ladder.finish();
  return out;
}

std::vector<BenchLadderRow> benchLadder(const BenchConfig& config,
                                        const std::vector<BenchTableRow>& rows) {
  std::vector<BenchLadderRow> out;
  for (const BenchSystem& system : config.systems) {
    for (std::size_t i = 0; i < config.ladder.scenarios.size(); ++i) {
      for (const BenchTableRow& row : rows) {
        if (row.system != system.name || row.scenario != config.ladder.scenarios[i]) continue;
        out.push_back(
            {row.system, row.scenario, config.ladder.x[i], row.solved_pct, row.median_wall_s});
      }
    }
  }
  return out;
}

std::string benchLadderCsv(const std::vector<BenchLadderRow>& rows) {
  std::ostringstream csv;
  csv << "system,scenario,x,solved_pct,median_wall_s\n";
  for (const BenchLadderRow& row : rows) {
    csv << row.system << ',' << row.scenario << ',' << row.x << ',' << std::fixed
        << std::setprecision(2) << row.solved_pct << ',';
    if (row.median_wall_s) csv << std::setprecision(4) << *row.median_wall_s;
    csv << std::defaultfloat << std::setprecision(6) << '\n';
  }
  return csv.str();
}

}  // namespace refinery::app
