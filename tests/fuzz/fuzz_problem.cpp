// libFuzzer target: the domains' problem readers (pick_place's problemFromConfig: paper
// scenarios, generators, scene files with goals; stack's towers), on the `problem:` mapping
// of a run config (or the whole input when it has none). Scene paths resolve against
// examples/pick_place, so the examples' scenes are read for real.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "manipulation/scenarios.h"
#include "refinery/config.h"
#include "stack/stack_problem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = refinery::fuzz::writeInput(
      "run.yaml", std::string(reinterpret_cast<const char*>(data), size));
  const std::string dir = std::string(REFINERY_SOURCE_DIR) + "/examples/pick_place";
  refinery::fuzz::expectOnlyRefineryErrors([&] {
    const YAML::Node root = refinery::loadYamlFile(file);
    const YAML::Node problem = root.IsMap() && root["problem"] ? root["problem"] : root;
    refinery::problemFromConfig(problem, file.string(), dir, 1);
  });
  refinery::fuzz::expectOnlyRefineryErrors([&] {
    const YAML::Node root = refinery::loadYamlFile(file);
    const YAML::Node problem = root.IsMap() && root["problem"] ? root["problem"] : root;
    refinery::stackProblemFromConfig(problem, file.string(), dir, 1);
  });
  return 0;
}
