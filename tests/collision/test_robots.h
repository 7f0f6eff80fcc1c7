#pragma once
// The robots the collision tests run on: the project's pr2_lite, and the real PR2 of the
// shared test data.

#include <filesystem>
#include <memory>

#include "refinery/robot_model.h"
#include "test_support.h"

namespace refinery::test {

inline std::filesystem::path pr2LiteUrdf() {
  return sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf";
}

/// Empty when REFINERY_SHARED_DATA is not set.
inline std::filesystem::path realPr2Urdf() {
  const auto dir = sharedDataDir();
  return dir.empty() ? dir : dir / "robots/pr2/pr2.urdf";
}

}  // namespace refinery::test
