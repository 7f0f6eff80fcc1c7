#include "bench/bench_runs_file.h"

#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "refinery/error.h"

namespace refinery::app {

std::vector<BenchRunRecord> readBenchRuns(const std::filesystem::path& file,
                                          const BenchConfig& config) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  std::map<std::string, std::size_t> system_index;
  for (std::size_t i = 0; i < config.systems.size(); ++i) system_index[config.systems[i].name] = i;

  std::map<std::tuple<std::size_t, BenchScenario, int>, BenchRunRecord> runs;
  std::size_t start = 0;
  for (int number = 1; start < text.size(); ++number) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // cut off by a kill: that run is not finished
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const std::string where = file.string() + ":" + std::to_string(number);
    BenchRunRecord run;
    try {
      run = BenchRunRecord::fromJson(line);
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    const auto it = system_index.find(run.system);
    if (it == system_index.end()) {
      throw Error(where + ": key 'system': '" + run.system + "' is not a system of " +
                  config.file.string());
    }
    run.system_index = it->second;
    runs[{run.system_index, run.scenario, run.environment}] = std::move(run);
  }
  std::vector<BenchRunRecord> out;
  for (auto& entry : runs) out.push_back(std::move(entry.second));
  return out;
}

}  // namespace refinery::app
