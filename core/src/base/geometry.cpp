#include "refinery/geometry.h"

namespace refinery {

Shape Shape::box(double x, double y, double z) {
  Shape s;
  s.type = Type::Box;
  s.box_size = Eigen::Vector3d(x, y, z);
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.type = Type::Sphere;
  s.radius = radius;
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = Type::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::fromMesh(std::shared_ptr<const TriangleMesh> mesh) {
  Shape s;
  s.type = Type::Mesh;
  s.mesh = std::move(mesh);
  return s;
}

const char* toString(Shape::Type type) {
  switch (type) {
    case Shape::Type::Box: return "box";
    case Shape::Type::Sphere: return "sphere";
    case Shape::Type::Cylinder: return "cylinder";
    case Shape::Type::Mesh: return "mesh";
  }
  return "unknown";
}

}  // namespace refinery
