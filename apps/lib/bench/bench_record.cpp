#include "bench/bench_record.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <nlohmann/json.hpp>

#include "refinery/error.h"

namespace refinery::app {

std::string BenchRunRecord::jsonLine() const {
  nlohmann::ordered_json json;
  json["system"] = system;
  if (scenario.named()) {
    json["scenario"] = scenario.text();
  } else {
    json["scenario"] = scenario.number();
  }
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
  json["plan_length"] = plan_length.value_or(0);  // the keys before it are as they were
  json["total_mp_calls"] = total_mp_calls.value_or(0);
  if (validated) {
    json["validated"] = *validated;
    json["validation"] = validation;
  }
  return json.dump();
}

BenchRunRecord BenchRunRecord::fromJson(const std::string& line) {
  const nlohmann::json json = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object()) throw Error("not a JSON object");
  std::string key;
  try {
    BenchRunRecord run;
    auto read = [&](const char* name, auto& field) {
      key = name;
      json.at(name).get_to(field);
    };
    read("system", run.system);
    key = "scenario";
    const nlohmann::json& scenario = json.at("scenario");
    if (scenario.is_string()) {
      run.scenario = BenchScenario(scenario.get<std::string>());
    } else {
      run.scenario = BenchScenario(scenario.get<int>());
    }
    read("env", run.environment);
    read("env_seed", run.env_seed);
    read("batch", run.batch);
    read("status", run.status);
    read("solved", run.solved);
    read("mp_calls", run.mp_calls);
    read("mp_time_s", run.mp_time_s);
    read("wall_time_s", run.wall_time_s);
    read("task_plans", run.task_plans);
    read("straight_checks", run.straight_checks);
    read("collision_checks", run.collision_checks);
    key = "paths";
    for (const nlohmann::json& path : json.at("paths")) {
      BenchPathRecord record;
      path.at("phase").get_to(record.phase);
      path.at("group").get_to(record.group);
      path.at("length").get_to(record.length);
      path.at("straight_line").get_to(record.straight);
      run.paths.push_back(std::move(record));
    }
    key = "plan_length";
    if (json.contains("plan_length")) run.plan_length = json.at("plan_length").get<std::size_t>();
    key = "total_mp_calls";
    if (json.contains("total_mp_calls"))
      run.total_mp_calls = json.at("total_mp_calls").get<std::size_t>();
    key = "validated";
    if (json.contains("validated")) {
      run.validated = json.at("validated").get<bool>();
      read("validation", run.validation);
    }
    return run;
  } catch (const nlohmann::json::exception&) {
    throw Error("key '" + key + "' is missing or has the wrong type");
  }
}

void sortBenchRuns(std::vector<BenchRunRecord>& runs) {
  std::sort(runs.begin(), runs.end(), [](const BenchRunRecord& a, const BenchRunRecord& b) {
    return std::tie(a.system_index, a.scenario, a.environment) <
           std::tie(b.system_index, b.scenario, b.environment);
  });
}

}  // namespace refinery::app
