// libFuzzer target: the MoveIt PlanningScene and MotionPlanRequest readers
// (refinery/moveit_yaml.h), both on every input, with the shipped Panda resolving link
// frames and joint names.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "fuzz_common.h"
#include "refinery/moveit_yaml.h"
#include "refinery/robot_model.h"

namespace {

const refinery::RobotModel& panda() {
  static const auto robot = [] {
    refinery::RobotLoadOptions options;
    options.load_meshes = false;  // the readers never look at the links' geometry
    return refinery::RobotModel::load(
        std::filesystem::path(REFINERY_SOURCE_DIR) / "examples/models/panda/panda.urdf", options);
  }();
  return *robot;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = refinery::fuzz::writeInput(
      "moveit.yaml", std::string(reinterpret_cast<const char*>(data), size));
  refinery::fuzz::expectOnlyRefineryErrors([&] { refinery::loadMoveItScene(file, &panda()); });
  refinery::fuzz::expectOnlyRefineryErrors([&] { refinery::loadMoveItRequest(file, &panda()); });
  return 0;
}
