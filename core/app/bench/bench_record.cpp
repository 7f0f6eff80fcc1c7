#include "bench/bench_record.h"

#include <algorithm>
#include <cmath>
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
  json["straight_checks"] = straight_checks;
  json["collision_checks"] = collision_checks;
  nlohmann::ordered_json path_list = nlohmann::ordered_json::array();
  for (const auto& p : paths) {
    nlohmann::ordered_json path;
    path["phase"] = p.phase;
    path["group"] = p.group;
    path["length"] = std::round(p.length * 1e4) / 1e4;
    path["straight_line"] = std::round(p.straight * 1e4) / 1e4;
    path_list.push_back(std::move(path));
  }
  json["paths"] = std::move(path_list);
  return json.dump();
}

void sortBenchRuns(std::vector<BenchRunRecord>& runs) {
  std::sort(runs.begin(), runs.end(), [](const BenchRunRecord& a, const BenchRunRecord& b) {
    return std::tie(a.system_index, a.scenario, a.environment) <
           std::tie(b.system_index, b.scenario, b.environment);
  });
}

}  // namespace refinery
