// Table I's arithmetic on hand-made run records: % solved over the runs made, averages over
// the environments every compare system solves, Student's t interval, median wall time,
// the CSV's exact header and empty fields, not-run runs left out.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/bench_plot.h"
#include "bench/bench_table.h"

namespace refinery::app {
namespace {

BenchConfig twoSystems() {
  BenchConfig config;
  config.scenarios = {1};
  config.systems = {BenchSystem{"B", "b.yaml", false, {}}, BenchSystem{"L", "l.yaml", true, {}}};
  config.compare = {"B", "L"};
  return config;
}

BenchRunRecord run(const std::string& system, int env, bool solved, std::size_t calls, double wall,
                   const std::string& status = "") {
  BenchRunRecord record;
  record.system = system;
  record.system_index = system == "B" ? 0 : 1;
  record.scenario = 1;
  record.environment = env;
  record.solved = solved;
  record.status = status.empty() ? (solved ? "solved" : "refinement_failed") : status;
  record.mp_calls = calls;
  record.mp_time_s = 0.1 * static_cast<double>(calls);
  record.wall_time_s = wall;
  record.straight_checks = 2 * calls;  // distinct from the MP calls, to tell the columns apart
  record.collision_checks = 100 * calls;
  record.plan_length = calls + 1;
  record.total_mp_calls = 3 * calls;  // as if two failed refinements came before
  return record;
}

TEST(BenchTable, AveragesOverEnvironmentsBothCompareSystemsSolve) {
  const BenchConfig config = twoSystems();
  const std::vector<BenchRunRecord> runs = {
      run("B", 0, true, 2, 1.0),  run("B", 1, true, 4, 2.0),
      run("B", 2, false, 9, 5.0), run("B", 3, true, 6, 3.0),
      run("L", 0, true, 10, 4.0), run("L", 1, true, 20, 1.0),
      run("L", 2, true, 30, 2.0), run("L", 3, false, 7, 9.0, "not_run")};
  const auto rows = benchTable(config, runs);
  ASSERT_EQ(rows.size(), 2u);
  const BenchTableRow& b = rows[0];
  const BenchTableRow& l = rows[1];
  EXPECT_EQ(b.n_envs, 4);
  EXPECT_EQ(b.solved, 3);
  EXPECT_DOUBLE_EQ(b.solved_pct, 75.0);
  // L did not run env 3, and B failed env 2: the common set is {0, 1}.
  EXPECT_EQ(b.n_averaged, 2);
  EXPECT_DOUBLE_EQ(*b.avg_mp_calls, 3.0);
  EXPECT_NEAR(*b.avg_mp_time_s, 0.3, 1e-12);
  // sd of {2, 4} is sqrt(2); t(1) = 12.706.
  EXPECT_NEAR(*b.ci95_mp_calls, 12.706 * std::sqrt(2.0) / std::sqrt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(*b.median_wall_s, 2.5);  // walls 1, 2, 3, 5
  // The work beside the MP calls, over the same common set {0, 1}.
  EXPECT_DOUBLE_EQ(*b.avg_straight_checks, 6.0);
  EXPECT_DOUBLE_EQ(*b.avg_collision_checks, 300.0);
  // The plan length is over B's own successes {0, 1, 3}: plans of 3, 5 and 7 steps.
  EXPECT_DOUBLE_EQ(*b.avg_plan_length, 5.0);
  // All refinements' calls, over the same set: {6, 12}.
  EXPECT_DOUBLE_EQ(*b.avg_total_mp_calls, 9.0);
  EXPECT_NEAR(*b.ci95_total_mp_calls, 12.706 * std::sqrt(18.0) / std::sqrt(2.0), 1e-9);

  EXPECT_EQ(l.n_envs, 3);
  EXPECT_EQ(l.not_run, 1);
  EXPECT_DOUBLE_EQ(l.solved_pct, 100.0);
  EXPECT_EQ(l.n_averaged, 2);
  EXPECT_DOUBLE_EQ(*l.avg_mp_calls, 15.0);
  EXPECT_DOUBLE_EQ(*l.median_wall_s, 2.0);
}

TEST(BenchTable, CsvHasTheExactHeaderAndEmptyFieldsForNoAverage) {
  BenchConfig config = twoSystems();
  const std::vector<BenchRunRecord> runs = {run("B", 0, false, 3, 1.0), run("L", 0, true, 5, 2.0)};
  const std::string csv = benchTableCsv(benchTable(config, runs));
  EXPECT_EQ(csv,
            "system,scenario,solved_pct,avg_mp_time_s,avg_mp_calls,median_wall_s,n_envs,"
            "avg_straight_checks,avg_collision_checks,avg_plan_length,avg_total_mp_calls\n"
            "B,1,0.00,,,1.0000,1,,,,\n"
            "L,1,100.00,,,2.0000,1,,,6.00,\n");
  config.compare.clear();  // L's own success is averaged: 5 calls, 10 pieces, 500 checks
  EXPECT_EQ(benchTableCsv(benchTable(config, runs)),
            "system,scenario,solved_pct,avg_mp_time_s,avg_mp_calls,median_wall_s,n_envs,"
            "avg_straight_checks,avg_collision_checks,avg_plan_length,avg_total_mp_calls\n"
            "B,1,0.00,,,1.0000,1,,,,\n"
            "L,1,100.00,0.5000,5.000,2.0000,1,10.00,500.0,6.00,15.000\n");
  // A run read from a runs.jsonl of before the total was recorded: no total average.
  std::vector<BenchRunRecord> old = runs;
  old[1].total_mp_calls.reset();
  EXPECT_FALSE(benchTable(config, old)[1].avg_total_mp_calls.has_value());
}

TEST(BenchTable, WithoutCompareSystemsEachRowAveragesItsOwnSuccesses) {
  BenchConfig config = twoSystems();
  config.compare.clear();
  const std::vector<BenchRunRecord> runs = {run("B", 0, false, 3, 1.0), run("L", 0, true, 5, 2.0)};
  const auto rows = benchTable(config, runs);
  EXPECT_FALSE(rows[0].avg_mp_calls.has_value());
  ASSERT_TRUE(rows[1].avg_mp_calls.has_value());
  EXPECT_DOUBLE_EQ(*rows[1].avg_mp_calls, 5.0);
  EXPECT_FALSE(rows[1].ci95_mp_calls.has_value());  // one value: no interval
}

TEST(BenchTable, MarkdownListsScenarioBySystemAndTheNotes) {
  BenchConfig config = twoSystems();
  config.scenarios = {1, 2};
  std::vector<BenchRunRecord> runs = {run("B", 0, true, 2, 1.0), run("L", 0, true, 4, 1.0)};
  BenchRunRecord other = run("L", 0, true, 8, 1.0);
  other.scenario = 2;
  runs.push_back(other);
  const std::string md = benchTableMarkdown(config, benchTable(config, runs), {"a note"});
  const auto b1 = md.find("| B | 1 |");
  const auto l1 = md.find("| L | 1 |");
  const auto b2 = md.find("| B | 2 |");
  const auto l2 = md.find("| L | 2 |");
  ASSERT_NE(b1, std::string::npos);
  ASSERT_NE(l2, std::string::npos);
  EXPECT_LT(b1, l1);
  EXPECT_LT(l1, b2);
  EXPECT_LT(b2, l2);
  EXPECT_NE(md.find("| B | 2 | 0.00 |"), std::string::npos);  // no run: 0 of 0
  EXPECT_NE(md.find("a note"), std::string::npos);
  // Every row has as many cells as the header.
  const auto cells = [](const std::string& line) {
    std::size_t n = 0;
    for (char c : line) n += c == '|';
    return n;
  };
  const std::string header = md.substr(0, md.find('\n'));
  const std::string row = md.substr(b1, md.find('\n', b1) - b1);
  EXPECT_EQ(cells(row), cells(header)) << row;
  EXPECT_NE(row.find("| 2.00 |"), std::string::npos) << row;  // B's own mean MP calls
}

TEST(BenchPlot, OneBarPerSystemAndScenarioInEachPanel) {
  BenchConfig config = twoSystems();
  config.scenarios = {1, 2};
  std::vector<BenchRunRecord> runs = {run("B", 0, true, 2, 1.0), run("L", 0, true, 4, 1.0)};
  for (BenchRunRecord r : {run("B", 0, true, 3, 1.0), run("L", 0, true, 5, 1.0)}) {
    r.scenario = 2;
    runs.push_back(r);
  }
  const std::string svg = benchPlotSvg(config, benchTable(config, runs), "t<1>");
  std::size_t bars = 0;
  for (auto at = svg.find("class=\"bar\""); at != std::string::npos;
       at = svg.find("class=\"bar\"", at + 1)) {
    ++bars;
  }
  EXPECT_EQ(bars, 8u);  // 2 panels x 2 scenarios x 2 systems
  EXPECT_NE(svg.find("t&lt;1&gt;"), std::string::npos);
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

}  // namespace
}  // namespace refinery::app
