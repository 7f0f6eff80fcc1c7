#include "refinery/refinement/refinement_rules.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/refinement/refiner.h"

namespace refinery {

namespace {

const char* kindName(StepOutcome::Kind kind) {
  switch (kind) {
    case StepOutcome::Kind::Success: return "success";
    case StepOutcome::Kind::MotionFailure: return "motion_failure";
    case StepOutcome::Kind::PreconditionViolation: return "precondition_violation";
  }
  return "unknown";
}

}  // namespace

YAML::Node RefinementRules::toYaml() const {
  YAML::Node node(YAML::NodeType::Map);
  node["stall_patience"] = stall_patience;
  node["refinements"] = refinements;
  YAML::Node costs(YAML::NodeType::Map);
  for (const auto& [patience, calls] : patience_costs) costs[patience] = calls;
  node["patience_costs"] = costs;
  YAML::Node tallies(YAML::NodeType::Map);
  for (const auto& [name, tally] : resample) {
    YAML::Node pair(YAML::NodeType::Sequence);
    pair.push_back(tally.tries);
    pair.push_back(tally.resolved);
    pair.SetStyle(YAML::EmitterStyle::Flow);
    tallies[name] = pair;
  }
  node["resample"] = tallies;
  return node;
}

RefinementRules RefinementRules::fromYaml(const YAML::Node& node, const std::string& source) {
  ConfigReader reader(node, source, "refinement_rules");
  if (!node.IsMap()) reader.fail("expected a mapping");
  RefinementRules rules;
  rules.stall_patience = static_cast<std::size_t>(reader.getInt("stall_patience", 0, 0, 100000000));
  rules.refinements = static_cast<int>(reader.getInt("refinements", 0, 0, 100000000));
  if (!reader.has("refinements")) reader.fail("missing required key 'refinements'");
  ConfigReader costs = reader.childReader("patience_costs");
  for (const auto& entry : costs.node()) {
    const std::string key = costs.keyText(entry.first);
    costs.allow(key);
    std::size_t patience = 0;
    double calls = -1.0;
    try {
      patience = entry.first.as<std::size_t>();
      calls = entry.second.as<double>();
    } catch (const YAML::Exception&) {
      costs.failAt(key, "expected a patience (an integer) mapped to a number of MP calls");
    }
    if (!std::isfinite(calls) || calls < 0.0) costs.failAt(key, "must be a finite number >= 0");
    rules.patience_costs[patience] = calls;
  }
  ConfigReader tallies = reader.childReader("resample");
  for (const auto& entry : tallies.node()) {
    const std::string key = tallies.keyText(entry.first);
    tallies.allow(key);
    const YAML::Node pair = entry.second;
    ResampleTally tally;
    bool ok = pair.IsSequence() && pair.size() == 2;
    if (ok) {
      try {
        tally.tries = pair[0].as<std::size_t>();
        tally.resolved = pair[1].as<std::size_t>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok || tally.resolved > tally.tries)
      tallies.failAt(key, "expected [tries, resolved], two integers with resolved <= tries");
    rules.resample[key] = tally;
  }
  reader.finish();
  return rules;
}

std::vector<std::string> RefinementRules::summary() const {
  auto calls = [this](std::size_t patience) {
    const auto it = patience_costs.find(patience);
    return it == patience_costs.end() ? std::string("no solution")
                                      : fmt::format("{:.2f} MP calls per solution", it->second);
  };
  std::vector<std::string> lines;
  lines.push_back(stall_patience == 0
                      ? "return at the fixed limit: " + calls(0) + " (no patience was cheaper)"
                      : fmt::format("return after {} stalled iterations: {} (fixed limit: {})",
                                    stall_patience, calls(stall_patience), calls(0)));
  for (const auto& [name, tally] : resample) {
    lines.push_back(fmt::format("{}: resolved {} of {} ({:.2f})", name, tally.resolved, tally.tries,
                                tally.rate()));
  }
  return lines;
}

std::string resampleClass(const RefinementProblem& problem, const RefinementFailure& failure,
                          int param) {
  std::size_t first_use = problem.operatorCount();
  for (std::size_t op = 0; op < problem.operatorCount() && first_use == problem.operatorCount();
       ++op) {
    const std::vector<int> used = problem.operatorParameters(op);
    if (std::find(used.begin(), used.end(), param) != used.end()) first_use = op;
  }
  const char* where =
      first_use == failure.op ? "own" : (first_use < failure.op ? "earlier" : "later");
  return std::string(kindName(failure.outcome.kind)) + "/" + problem.parameters()[param].type +
         "/" + where;
}

int chooseResample(const RefinementRules& rules, const RefinementProblem& problem,
                   const RefinementFailure& failure, const std::vector<int>& candidates, Rng& rng) {
  std::vector<double> weights;
  weights.reserve(candidates.size());
  double total = 0.0;
  for (int c : candidates) {
    const auto it = rules.resample.find(resampleClass(problem, failure, c));
    weights.push_back(it == rules.resample.end() ? ResampleTally{}.rate() : it->second.rate());
    total += weights.back();
  }
  double u = rng.uniform01() * total;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (u < weights[i]) return candidates[i];
    u -= weights[i];
  }
  return candidates.back();  // rounding at the top end
}

}  // namespace refinery
