#include "bench/bench_outputs.h"

#include "bench/bench_ladder.h"
#include "bench/bench_ladder_plot.h"
#include "bench/bench_plot.h"
#include "bench/bench_table.h"
#include "refinery/atomic_file.h"

namespace refinery::app {

void writeBenchOutputs(const std::filesystem::path& out, const BenchConfig& config,
                       const std::vector<BenchRunRecord>& runs, const BenchOutputText& text) {
  std::string jsonl;
  for (const BenchRunRecord& run : runs) jsonl += run.jsonLine() + "\n";
  writeFileAtomically(out / "runs.jsonl", jsonl);

  const std::vector<BenchTableRow> rows = benchTable(config, runs);
  writeFileAtomically(out / "table1.md", "# Table I (refinery bench)\n\n" +
                                             benchTableMarkdown(config, rows, text.notes));
  writeFileAtomically(out / "table1.csv", benchTableCsv(rows));
  const std::string what = text.config + (text.quick ? " (--quick)" : "") + ", " +
                           std::to_string(config.environments) + " environments per scenario";
  writeFileAtomically(out / "table1.svg", benchPlotSvg(config, rows, "Table I: " + what));
  if (config.ladder.scenarios.empty()) return;
  const std::vector<BenchLadderRow> ladder = benchLadder(config, rows);
  writeFileAtomically(out / "ladder.csv", benchLadderCsv(ladder));
  writeFileAtomically(out / "ladder.svg", benchLadderSvg(config, ladder, "Ladder: " + what));
}

}  // namespace refinery::app
