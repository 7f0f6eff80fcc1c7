#pragma once
/// @file
/// Geometric value types shared by robot models, scenes and collision worlds.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace refinery {

/// A rigid transform (rotation + translation), world_T_body unless named otherwise.
using Pose = Eigen::Isometry3d;

/// A triangle mesh in metres, in its body's frame (scale already applied).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::string source;  ///< the file it was read from, for messages
};

/// A collision primitive or mesh. Boxes and cylinders are centred on their frame's origin;
/// a cylinder's axis is the frame's z axis (URDF convention).
struct Shape {
  enum class Type { Box, Sphere, Cylinder, Mesh };
  Type type = Type::Box;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full extents of a box
  double radius = 0.0;                                 ///< sphere or cylinder
  double length = 0.0;                                 ///< cylinder
  std::shared_ptr<const TriangleMesh> mesh;            ///< mesh (shared, immutable)

  static Shape box(double x, double y, double z);
  static Shape sphere(double radius);
  static Shape cylinder(double radius, double length);
  static Shape fromMesh(std::shared_ptr<const TriangleMesh> mesh);
};

/// A shape placed in a body's frame.
struct PlacedShape {
  Shape shape;
  Pose origin = Pose::Identity();
};

/// "box", "sphere", "cylinder" or "mesh".
const char* toString(Shape::Type type);

}  // namespace refinery
