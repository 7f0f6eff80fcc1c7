// libFuzzer target: the scene loader (Scene::load: YAML, shapes, tables, objects, regions,
// the robot's initial state). Mesh files it names are looked up in an empty folder.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "refinery/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = refinery::fuzz::writeInput(
      "scene.yaml", std::string(reinterpret_cast<const char*>(data), size));
  refinery::fuzz::expectOnlyRefineryErrors([&] { refinery::Scene::load(file); });
  return 0;
}
