#include "bench/bench_table.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace refinery::app {

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Summed in order, so every column's average is the same to the bit as before.
double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

/// Half width of the 95% CI of the mean of `values` (Student's t; empty below 2 values).
std::optional<double> ci95(const std::vector<double>& values) {
  if (values.size() < 2) return std::nullopt;
  const double n = static_cast<double>(values.size());
  const double m = mean(values);
  double squares = 0.0;
  for (double v : values) squares += (v - m) * (v - m);
  return tQuantile95(static_cast<int>(values.size()) - 1) * std::sqrt(squares / (n - 1.0)) /
         std::sqrt(n);
}

std::string fixed(const std::optional<double>& value, int precision) {
  if (!value) return "";
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << *value;
  return text.str();
}

}  // namespace

double tQuantile95(int df) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (df <= 0) return 0.0;
  if (df <= 30) return table[df - 1];
  if (df <= 40) return 2.021;
  if (df <= 60) return 2.000;
  if (df <= 120) return 1.980;
  return 1.960;
}

std::vector<BenchTableRow> benchTable(const BenchConfig& config,
                                      const std::vector<BenchRunRecord>& runs) {
  // (scenario, environment) solved by every compare system.
  std::map<std::tuple<std::string, BenchScenario, int>, bool> solved;
  for (const BenchRunRecord& run : runs) {
    if (run.ran()) solved[{run.system, run.scenario, run.environment}] = run.solved;
  }
  auto solvedByCompare = [&](const BenchScenario& scenario, int env) {
    for (const std::string& system : config.compare) {
      const auto it = solved.find({system, scenario, env});
      if (it == solved.end() || !it->second) return false;
    }
    return true;
  };

  std::vector<BenchTableRow> rows;
  for (const BenchSystem& system : config.systems) {
    for (const BenchScenario& scenario : config.scenarios) {
      BenchTableRow row;
      row.system = system.name;
      row.scenario = scenario;
      std::vector<double> walls, calls, times, straights, checks, plan_lengths, totals;
      bool every_total = true;
      double own_calls = 0.0;
      for (const BenchRunRecord& run : runs) {
        if (run.system != system.name || run.scenario != scenario) continue;
        if (!run.ran()) {
          ++row.not_run;
          continue;
        }
        ++row.n_envs;
        walls.push_back(run.wall_time_s);
        if (!run.solved) continue;
        ++row.solved;
        own_calls += static_cast<double>(run.mp_calls);
        if (run.plan_length) plan_lengths.push_back(static_cast<double>(*run.plan_length));
        if (!solvedByCompare(scenario, run.environment)) continue;
        calls.push_back(static_cast<double>(run.mp_calls));
        times.push_back(run.mp_time_s);
        straights.push_back(static_cast<double>(run.straight_checks));
        checks.push_back(static_cast<double>(run.collision_checks));
        if (run.total_mp_calls) {
          totals.push_back(static_cast<double>(*run.total_mp_calls));
        } else {
          every_total = false;
        }
      }
      row.solved_pct = row.n_envs == 0 ? 0.0 : 100.0 * row.solved / row.n_envs;
      row.n_averaged = static_cast<int>(calls.size());
      if (!calls.empty()) {
        row.avg_mp_calls = mean(calls);
        row.avg_mp_time_s = mean(times);
        row.avg_straight_checks = mean(straights);
        row.avg_collision_checks = mean(checks);
        row.ci95_mp_calls = ci95(calls);
        if (every_total) {
          row.avg_total_mp_calls = mean(totals);
          row.ci95_total_mp_calls = ci95(totals);
        }
      }
      if (!walls.empty()) row.median_wall_s = median(walls);
      if (row.solved > 0) row.own_mp_calls = own_calls / row.solved;
      if (!plan_lengths.empty()) row.avg_plan_length = mean(plan_lengths);
      rows.push_back(row);
    }
  }
  return rows;
}

std::string benchTableCsv(const std::vector<BenchTableRow>& rows) {
  std::ostringstream csv;
  csv << "system,scenario,solved_pct,avg_mp_time_s,avg_mp_calls,median_wall_s,n_envs,"
         "avg_straight_checks,avg_collision_checks,avg_plan_length,avg_total_mp_calls\n";
  for (const BenchTableRow& row : rows) {
    csv << row.system << ',' << row.scenario << ',' << fixed(row.solved_pct, 2) << ','
        << fixed(row.avg_mp_time_s, 4) << ',' << fixed(row.avg_mp_calls, 3) << ','
        << fixed(row.median_wall_s, 4) << ',' << row.n_envs << ','
        << fixed(row.avg_straight_checks, 2) << ',' << fixed(row.avg_collision_checks, 1) << ','
        << fixed(row.avg_plan_length, 2) << ',' << fixed(row.avg_total_mp_calls, 3) << '\n';
  }
  return csv.str();
}

std::string benchTableMarkdown(const BenchConfig& config, const std::vector<BenchTableRow>& rows,
                               const std::vector<std::string>& notes) {
  std::ostringstream md;
  md << "| System | Scenario | % Solved | Avg MP Time (s) | Avg # MP Calls | 95% CI MP calls | "
        "averaged over | Median wall (s) | envs run | Avg # MP calls, all own successes | "
        "Avg # straight checks | Avg # collision checks | Avg plan length (steps) | "
        "Avg # MP calls, all refinements |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto dash = [](const std::string& text) { return text.empty() ? std::string("–") : text; };
  for (const BenchScenario& scenario : config.scenarios) {
    for (const BenchTableRow& row : rows) {
      if (row.scenario != scenario) continue;
      std::string ci = "–";
      if (row.ci95_mp_calls) ci = "± " + fixed(row.ci95_mp_calls, 2);
      md << "| " << row.system << " | " << row.scenario << " | " << fixed(row.solved_pct, 2)
         << " | " << dash(fixed(row.avg_mp_time_s, 3)) << " | " << dash(fixed(row.avg_mp_calls, 2))
         << " | " << ci << " | " << row.n_averaged << " | " << dash(fixed(row.median_wall_s, 3))
         << " | " << row.n_envs
         << (row.not_run > 0 ? " (" + std::to_string(row.not_run) + " not run)" : "") << " | "
         << dash(fixed(row.own_mp_calls, 2)) << " | " << dash(fixed(row.avg_straight_checks, 2))
         << " | " << dash(fixed(row.avg_collision_checks, 0)) << " | "
         << dash(fixed(row.avg_plan_length, 2)) << " | " << dash(fixed(row.avg_total_mp_calls, 2))
         << (row.ci95_total_mp_calls ? " ± " + fixed(row.ci95_total_mp_calls, 2) : std::string())
         << " |\n";
    }
  }
  md << "\n";
  std::string compare;
  for (const std::string& system : config.compare)
    compare += (compare.empty() ? "" : " and ") + system;
  md << "MP time and calls are of the final refinement, averaged over the environments that "
     << (compare.empty() ? std::string("the system") : compare + " and the row's system")
     << " solve (\"averaged over\"); the 95% confidence interval of the mean MP calls uses "
        "Student's t. % solved is over the environments run. \"all own successes\" averages the "
        "MP calls over every environment the row's system solves, whoever else fails it. The "
        "straight and collision checks are the work no MP call counts, over the same environments "
        "as the MP "
        "calls: the straight pieces (approach, lift, place, retreat) checked before a transit, "
        "and the collision checks of those pieces and of the MP calls together. The plan length is "
        "the "
        "mean number of symbolic steps of the row's own solutions. \"All refinements\" counts the "
        "MP "
        "calls of every refinement of a run, the failed ones before a replan too, over the same "
        "environments.\n";
  for (const std::string& note : notes) md << "\n" << note << "\n";
  return md.str();
}

}  // namespace refinery::app
