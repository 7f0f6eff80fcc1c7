#pragma once
/// @file
/// Helpers of the CollisionWorld conformance suite that other collision tests can use on
/// their own: a small planar-arm robot written to a temporary folder, and shorthands for
/// placed shapes and poses. No tests are defined here.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "refinery/collision_world.h"
#include "refinery/geometry.h"
#include "refinery/robot_model.h"

namespace refinery::testing {

/// The planar test arm: base_link (a 0.4 x 0.4 x 0.5 box standing on the origin),
/// shoulder (revolute about z at height 0.25) -> upper_arm (0.6 long along x), elbow at
/// x = 0.6 -> forearm (0.5 long), fixed wrist at its end -> hand (a sphere of 0.05).
/// Folding the elbow to 2.8 rad swings forearm and hand into the base.
inline const char* conformanceArmUrdf() {
  return R"(<?xml version="1.0"?>
<robot name="conformance_arm">
  <link name="world_link"/>
  <link name="base_link">
    <collision><origin xyz="0 0 0.25"/><geometry><box size="0.4 0.4 0.5"/></geometry></collision>
  </link>
  <link name="upper_arm">
    <collision><origin xyz="0.3 0 0"/><geometry><box size="0.6 0.1 0.1"/></geometry></collision>
  </link>
  <link name="forearm">
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.08 0.08"/></geometry></collision>
  </link>
  <link name="hand">
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="base_fixed" type="fixed"><parent link="world_link"/><child link="base_link"/></joint>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/><child link="upper_arm"/><origin xyz="0 0 0.25"/>
    <axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/><origin xyz="0.6 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" effort="10" velocity="1"/>
  </joint>
  <joint name="wrist" type="fixed"><parent link="forearm"/><child link="hand"/><origin xyz="0.5 0 0"/></joint>
</robot>
)";
}

/// An SRDF for the arm that disables the base_link / forearm pair.
inline const char* conformanceArmSrdf() {
  return R"(<?xml version="1.0"?>
<robot name="conformance_arm">
  <group name="arm"><chain base_link="base_link" tip_link="hand"/></group>
  <disable_collisions link1="base_link" link2="forearm" reason="Test"/>
</robot>
)";
}

/// Writes the arm to a fresh temporary folder and loads it, with or without the SRDF.
inline std::shared_ptr<const RobotModel> loadConformanceArm(bool with_srdf) {
  namespace fs = std::filesystem;
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const fs::path dir =
      fs::temp_directory_path() / ("refinery_conformance_" + std::to_string(stamp) + "_" +
                                   std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  const fs::path urdf = dir / "conformance_arm.urdf";
  std::ofstream(urdf) << conformanceArmUrdf();
  RobotLoadOptions options;
  if (with_srdf) {
    options.srdf = dir / "arm_with_disabled_pair.srdf";
    std::ofstream(options.srdf) << conformanceArmSrdf();
  }
  auto model = RobotModel::load(urdf, options);
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  return model;
}

inline std::vector<PlacedShape> single(const Shape& shape, const Pose& origin = Pose::Identity()) {
  PlacedShape placed;
  placed.shape = shape;
  placed.origin = origin;
  return {placed};
}

inline Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

inline std::vector<std::pair<std::string, std::string>> pairsOf(const CollisionReport& report) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& c : report.contacts) out.emplace_back(c.body_a, c.body_b);
  return out;
}

}  // namespace refinery::testing
