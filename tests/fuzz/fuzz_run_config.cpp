// libFuzzer target: the run-config loader (RunConfig::load: YAML, every key, paths,
// plugin specs). Files it names are looked up in an empty folder, so they are missing.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "refinery/run_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = refinery::fuzz::writeInput(
      "run.yaml", std::string(reinterpret_cast<const char*>(data), size));
  refinery::fuzz::expectOnlyRefineryErrors([&] {
    const refinery::RunConfig config = refinery::RunConfig::load(file);
    (void)config.pluginSpecs();
  });
  return 0;
}
