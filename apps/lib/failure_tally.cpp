#include "failure_tally.h"

#include <algorithm>
#include <sstream>

namespace refinery::app {

void FailureTally::onStep(std::size_t op, const StepOutcome& outcome) {
  if (outcome.ok() || problem_ == nullptr) return;
  std::string detail = outcome.detail;
  if (detail.empty()) detail = outcome.predicate;
  ++counts_[{problem_->operatorName(op), detail}];
  ++total_;
}

std::vector<FailureTally::Entry> FailureTally::entries() const {
  std::vector<Entry> out;
  out.reserve(counts_.size());
  for (const auto& [key, count] : counts_) out.push_back({key.first, key.second, count});
  // counts_ is ordered by (step, detail): a stable sort by count keeps that order in ties.
  std::stable_sort(out.begin(), out.end(),
                   [](const Entry& a, const Entry& b) { return a.count > b.count; });
  return out;
}

nlohmann::json FailureTally::json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Entry& e : entries())
    out.push_back({{"step", e.step}, {"detail", e.detail}, {"count", e.count}});
  return out;
}

std::string failureSummary(const FailureTally& tally, std::size_t limit) {
  std::ostringstream out;
  const std::vector<FailureTally::Entry> entries = tally.entries();
  for (std::size_t i = 0; i < entries.size() && i < limit; ++i)
    out << "  " << entries[i].count << "x " << entries[i].step << ": " << entries[i].detail << "\n";
  return out.str();
}

}  // namespace refinery::app
