#include "bench/bench_record.h"

#include <algorithm>
#include <tuple>

#include <nlohmann/json.hpp>

namespace refinery {

std::string BenchRunRecord::jsonLine() const {
  nlohmann::ordered_json json;
  json["system"] = system;
  json["scenario"] = scenario;
  json["env"] = environment;
  json["env_seed"] = env_seed;
  json["batch"] = batch;
  json["status"] = status;
  json["solved"] = solved;
  json["mp_calls"] = mp_calls;
  json["mp_time_s"] = mp_time_s;
  json["wall_time_s"] = wall_time_s;
  json["task_plans"] = task_plans;
  return json.dump();
}

void sortBenchRuns(std::vector<BenchRunRecord>& runs) {
  std::sort(runs.begin(), runs.end(), [](const BenchRunRecord& a, const BenchRunRecord& b) {
    return std::tie(a.system_index, a.scenario, a.environment) <
           std::tie(b.system_index, b.scenario, b.environment);
  });
}

}  // namespace refinery
