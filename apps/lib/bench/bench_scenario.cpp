#include "bench/bench_scenario.h"

#include <cctype>

#include "refinery/config.h"
#include "refinery/error.h"

namespace refinery::app {

bool validBenchScenarioName(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return false;
  }
  return true;
}

BenchScenario readBenchScenario(const YAML::Node& item, const std::string& file,
                                const std::string& key) {
  const std::string where = nodeLocation(file, item) + ": " + key + ": ";
  int number = 0;
  try {
    number = item.as<int>();
  } catch (const YAML::Exception&) {
    const std::string name = item.IsScalar() ? item.Scalar() : "";
    if (validBenchScenarioName(name)) return BenchScenario(name);
    throw ConfigError(where +
                      "expected a scenario number or a name (a letter, then letters, digits, "
                      "'_', '-' or '.'), got '" +
                      item.as<std::string>("?") + "'");
  }
  if (number < 1) throw ConfigError(where + "a scenario number is >= 1");
  return BenchScenario(number);
}

}  // namespace refinery::app
