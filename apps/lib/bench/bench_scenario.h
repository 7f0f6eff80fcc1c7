#pragma once
/// @file
/// A scenario of a bench: a number (Table I's 1-5, the paper scenario generators) or a name
/// (examples/tamp/'s hanoi_3, clutter_ladder_04: one run config per problem). A numbered
/// scenario stays a number everywhere (runs.jsonl, the seeds, file names), so a numbered
/// bench writes what it wrote before names existed.

#include <ostream>
#include <string>
#include <utility>

#include <yaml-cpp/yaml.h>

namespace refinery::app {

class BenchScenario {
 public:
  BenchScenario() = default;
  // Implicit: a number or a name is a scenario wherever one is expected.
  BenchScenario(int number) : number_(number) {}
  BenchScenario(std::string name) : name_(std::move(name)) {}
  BenchScenario(const char* name) : name_(name) {}

  bool named() const { return !name_.empty(); }
  int number() const { return number_; }  ///< 0 for a named scenario
  /// What "{N}" becomes in a system's config path and how tables print it: "3", "hanoi_3".
  std::string text() const { return named() ? name_ : std::to_string(number_); }
  /// For a file name: "scenario3" (as before names existed), "hanoi_3".
  std::string fileStem() const { return named() ? name_ : "scenario" + std::to_string(number_); }
  /// For prose: "scenario 3", "hanoi_3".
  std::string label() const { return named() ? name_ : "scenario " + std::to_string(number_); }

  /// Numbers first, in order; then names, alphabetically (runs.jsonl's order).
  friend bool operator<(const BenchScenario& a, const BenchScenario& b) {
    if (a.named() != b.named()) return !a.named();
    return a.named() ? a.name_ < b.name_ : a.number_ < b.number_;
  }
  friend bool operator==(const BenchScenario& a, const BenchScenario& b) {
    return a.number_ == b.number_ && a.name_ == b.name_;
  }
  friend bool operator!=(const BenchScenario& a, const BenchScenario& b) { return !(a == b); }
  friend std::ostream& operator<<(std::ostream& out, const BenchScenario& s) {
    return out << s.text();
  }

 private:
  int number_ = 0;
  std::string name_;
};

/// Whether `name` may name a scenario: a letter, then letters, digits, '_', '-' or '.', so
/// that it is a file name, never a number, and splits cleanly out of `--run L/hanoi_3/0`.
bool validBenchScenarioName(const std::string& name);

/// A scenario of a bench config's list `key` (e.g. "scenarios", "ladder.scenarios"): an
/// integer >= 1 or a valid name. Throws ConfigError naming file:line:column and `key`.
BenchScenario readBenchScenario(const YAML::Node& item, const std::string& file,
                                const std::string& key);

}  // namespace refinery::app
