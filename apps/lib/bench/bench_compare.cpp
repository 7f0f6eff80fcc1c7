#include "bench/bench_compare.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace refinery::app {

namespace {

std::string fixed(double value, int precision, bool sign = false) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << (sign ? std::showpos : std::noshowpos)
       << value;
  return text.str();
}

std::string callsCell(const BenchTableRow& row) {
  if (!row.avg_mp_calls) return "–";
  return fixed(*row.avg_mp_calls, 2) +
         (row.ci95_mp_calls ? " ± " + fixed(*row.ci95_mp_calls, 2) : std::string()) + " (" +
         std::to_string(row.n_averaged) + ")";
}

}  // namespace

std::vector<BenchComparisonRow> compareBenchTables(const std::vector<BenchTableRow>& a,
                                                   const std::vector<BenchTableRow>& b) {
  std::vector<BenchComparisonRow> out;
  for (const BenchTableRow& row_a : a) {
    for (const BenchTableRow& row_b : b) {
      if (row_b.system != row_a.system || row_b.scenario != row_a.scenario) continue;
      BenchComparisonRow row;
      row.system = row_a.system;
      row.scenario = row_a.scenario;
      row.a = row_a;
      row.b = row_b;
      if (row_a.avg_mp_calls && row_b.avg_mp_calls) {
        row.mp_calls_change = *row_b.avg_mp_calls - *row_a.avg_mp_calls;
        if (row_a.ci95_mp_calls && row_b.ci95_mp_calls) {
          // Each row's interval is t(n-1) * s / sqrt(n): its standard error comes back out.
          const double se_a = *row_a.ci95_mp_calls / tQuantile95(row_a.n_averaged - 1);
          const double se_b = *row_b.ci95_mp_calls / tQuantile95(row_b.n_averaged - 1);
          const double va = se_a * se_a, vb = se_b * se_b;
          if (va + vb == 0.0) {
            row.mp_calls_ci95 = 0.0;  // no spread on either side: any change is real
          } else {
            // Welch-Satterthwaite degrees of freedom, rounded down (the wider interval).
            const double df = (va + vb) * (va + vb) /
                              (va * va / (row_a.n_averaged - 1) + vb * vb / (row_b.n_averaged - 1));
            row.mp_calls_ci95 = tQuantile95(static_cast<int>(std::floor(df))) * std::sqrt(va + vb);
          }
          row.significant = std::fabs(*row.mp_calls_change) > *row.mp_calls_ci95;
        }
      }
      out.push_back(row);
    }
  }
  return out;
}

std::string benchComparisonMarkdown(const std::vector<BenchComparisonRow>& rows,
                                    const std::string& a_name, const std::string& b_name) {
  std::ostringstream md;
  md << "A: " << a_name << "\nB: " << b_name << "\n\n"
     << "| System | Scenario | % solved A | % solved B | Avg # MP calls A | Avg # MP calls B | "
        "change B − A (95% CI) | significant |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const BenchComparisonRow& row : rows) {
    std::string change = "–";
    if (row.mp_calls_change) {
      change = fixed(*row.mp_calls_change, 2, true);
      if (row.mp_calls_ci95) change += " ± " + fixed(*row.mp_calls_ci95, 2);
    }
    md << "| " << row.system << " | " << row.scenario << " | " << fixed(row.a.solved_pct, 2)
       << " | " << fixed(row.b.solved_pct, 2) << " | " << callsCell(row.a) << " | "
       << callsCell(row.b) << " | " << change << " | "
       << (row.significant ? "yes" : (row.mp_calls_ci95 ? "no" : "–")) << " |\n";
  }
  md << "\nAvg # MP calls: the mean over the environments each folder averages (their count in "
        "parentheses) ± its 95% interval. A change is significant when its 95% interval "
        "(Welch's t) excludes 0.\n";
  return md.str();
}

}  // namespace refinery::app
