#include "bench/bench_training.h"

#include <map>
#include <sstream>

#include "learning/training_curves.h"
#include "refinery/atomic_file.h"

namespace refinery::app {

bool writeBenchTraining(const std::filesystem::path& out, const BenchConfig& config,
                        const std::vector<BenchTrainingRecord>& trainings) {
  if (trainings.empty()) return false;
  std::ostringstream csv;
  csv << "system,scenario,batch,seed,finished,problems_done,problems,wall_time_s,episodes,"
         "mp_calls,first_quarter_reward,last_quarter_reward\n";
  // Curves by scenario, then system (in the config's order), over the batches with episodes.
  std::map<BenchScenario, std::map<std::size_t, std::vector<TrainingCurves>>> curves;
  for (const BenchTrainingRecord& t : trainings) {
    const auto& e = t.episodes;
    std::size_t calls = 0;
    for (const auto& episode : e) calls += episode.mp_calls;
    csv << t.system << "," << t.scenario.label() << "," << t.batch << "," << t.seed << ","
        << (t.finished ? "true" : "false") << "," << t.problems_done << "," << t.problems << ","
        << t.wall_time_s << "," << e.size() << "," << calls << "," << firstQuarterMeanReward(e)
        << "," << lastQuarterMeanReward(e) << "\n";
    if (e.empty()) continue;
    std::size_t system = 0;
    while (system < config.systems.size() && config.systems[system].name != t.system) ++system;
    curves[t.scenario][system].push_back(trainingCurves(e));
  }
  writeFileAtomically(out / "training.csv", csv.str());

  std::vector<std::string> rows;
  std::vector<std::vector<std::pair<std::string, TrainingCurves>>> lines;
  for (const auto& [scenario, by_system] : curves) {
    rows.push_back(scenario.label());
    lines.emplace_back();
    for (const auto& [system, batches] : by_system) {
      lines.back().emplace_back(
          config.systems[system].name + " (mean of " + std::to_string(batches.size()) + " batches)",
          meanCurves(batches));
    }
  }
  writeFileAtomically(out / "training.svg",
                      trainingCurvesSvg("Training curves of the learning systems", rows, lines));
  return true;
}

}  // namespace refinery::app
