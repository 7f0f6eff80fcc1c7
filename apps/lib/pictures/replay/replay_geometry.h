#pragma once
/// @file
/// The shapes of the browser replay as JSON: primitives as primitives, meshes once each
/// as base64 buffers (float32 vertex positions, uint32 triangle indices) that every use
/// refers to by index; and the robot's links drawn from the URDF's visual geometry.

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "refinery/geometry.h"
#include "refinery/robot_model.h"

namespace refinery::app::detail::replay {

/// A pose as [x, y, z, qx, qy, qz, qw] (three.js's order).
std::vector<double> poseArray(const Pose& pose);
/// Standard base64 (RFC 4648, with padding) of raw bytes.
std::string base64(const void* data, std::size_t size);

/// Collects the meshes shapes refer to, each once.
class MeshPool {
 public:
  /// {"type": "box", "size": [...]} / sphere / cylinder / {"type": "mesh", "mesh": INDEX},
  /// each with "origin" (poseArray) and, when given, "color" (RGBA).
  nlohmann::json shape(const PlacedShape& placed, const std::vector<double>& color = {});
  /// [{"positions": base64, "indices": base64, "source": file}], in index order.
  nlohmann::json meshes() const;
  std::size_t bytes() const { return bytes_; }

 private:
  std::map<const TriangleMesh*, int> index_;
  /// Held, not only pointed to: the visual meshes live no longer than robotDrawing().
  std::vector<std::shared_ptr<const TriangleMesh>> order_;
  std::size_t bytes_ = 0;
};

/// One robot link as drawn: its name, its index in the RobotModel, and its shapes.
struct LinkDrawing {
  std::string name;
  int link = -1;
  nlohmann::json shapes = nlohmann::json::array();
  bool from_visual = false;  ///< false: the URDF has no <visual> here; collision shapes drawn
};

/// The links of `robot` that have anything to draw: the URDF's <visual> elements (meshes
/// read with assimp, URDF material colours), and the collision shapes of links that have
/// no <visual> (pr2_lite describes only collision boxes). Throws ModelError naming the URDF
/// and the URI of a visual mesh that cannot be found or read.
std::vector<LinkDrawing> robotDrawing(const RobotModel& robot, const std::filesystem::path& urdf,
                                      MeshPool& meshes);

}  // namespace refinery::app::detail::replay
