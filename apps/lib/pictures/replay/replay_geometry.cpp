#include "pictures/replay/replay_geometry.h"

#include <fstream>
#include <memory>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "refinery/error.h"
#include "refinery/mesh_io.h"

namespace refinery::app::detail::replay {

std::vector<double> poseArray(const Pose& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d t = pose.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

std::string base64(const void* data, std::size_t size) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const unsigned a = bytes[i];
    const unsigned b = i + 1 < size ? bytes[i + 1] : 0u;
    const unsigned c = i + 2 < size ? bytes[i + 2] : 0u;
    const unsigned triple = (a << 16) | (b << 8) | c;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

nlohmann::json MeshPool::shape(const PlacedShape& placed, const std::vector<double>& color) {
  const Shape& s = placed.shape;
  nlohmann::json out = {{"type", toString(s.type)}, {"origin", poseArray(placed.origin)}};
  switch (s.type) {
    case Shape::Type::Box: out["size"] = {s.box_size.x(), s.box_size.y(), s.box_size.z()}; break;
    case Shape::Type::Sphere: out["radius"] = s.radius; break;
    case Shape::Type::Cylinder:
      out["radius"] = s.radius;
      out["length"] = s.length;
      break;
    case Shape::Type::Mesh: {
      if (s.mesh == nullptr || s.mesh->triangles.empty()) return nullptr;
      const auto [it, inserted] = index_.emplace(s.mesh.get(), static_cast<int>(order_.size()));
      if (inserted) order_.push_back(s.mesh);
      out["mesh"] = it->second;
      break;
    }
  }
  if (!color.empty()) out["color"] = color;
  return out;
}

nlohmann::json MeshPool::meshes() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& mesh : order_) {
    // float32 is ample for drawing (0.1 mm at 1 km) and halves the page.
    std::vector<float> positions;
    positions.reserve(mesh->vertices.size() * 3);
    for (const auto& v : mesh->vertices) {
      positions.push_back(static_cast<float>(v.x()));
      positions.push_back(static_cast<float>(v.y()));
      positions.push_back(static_cast<float>(v.z()));
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(mesh->triangles.size() * 3);
    for (const auto& t : mesh->triangles) {
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(t[k]));
    }
    out.push_back({{"positions", base64(positions.data(), positions.size() * sizeof(float))},
                   {"indices", base64(indices.data(), indices.size() * sizeof(std::uint32_t))},
                   {"source", mesh->source}});
  }
  return out;
}

namespace {

Pose toPose(const urdf::Pose& p) {
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  pose.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                      .normalized()
                      .toRotationMatrix();
  return pose;
}

/// The folders a URDF's mesh URIs are tried against: its own and every one above it, as
/// RobotModel::load does for the collision meshes.
std::vector<std::filesystem::path> meshBases(const std::filesystem::path& urdf) {
  std::vector<std::filesystem::path> bases;
  for (std::filesystem::path p = std::filesystem::absolute(urdf).parent_path();;
       p = p.parent_path()) {
    bases.push_back(p);
    if (p == p.parent_path()) break;
  }
  return bases;
}

/// One <visual> as a PlacedShape; a mesh read (once per file and scale) through `cache`.
PlacedShape visualShape(const urdf::Visual& visual, const std::filesystem::path& urdf,
                        std::map<std::string, std::shared_ptr<TriangleMesh>>& cache) {
  PlacedShape placed;
  placed.origin = toPose(visual.origin);
  const urdf::Geometry& g = *visual.geometry;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      placed.shape = Shape::box(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::SPHERE:
      placed.shape = Shape::sphere(static_cast<const urdf::Sphere&>(g).radius);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      placed.shape = Shape::cylinder(c.radius, c.length);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
      std::ostringstream key;
      key << m.filename << ' ' << scale.transpose();
      auto& mesh = cache[key.str()];
      if (mesh == nullptr) {
        const MeshResolution found = resolveMeshUri(m.filename, meshBases(urdf));
        if (found.file.empty())
          throw ModelError(urdf.string() + ": visual mesh '" + m.filename + "' not found");
        mesh = loadMesh(found.file, scale);
      }
      placed.shape = Shape::fromMesh(mesh);
      break;
    }
  }
  return placed;
}

urdf::ModelInterfaceSharedPtr readUrdf(const std::filesystem::path& urdf) {
  std::ifstream in(urdf, std::ios::binary);
  if (!in) throw ModelError(urdf.string() + ": cannot open URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  // RobotModel::load has read this file already, so it parses; stay safe anyway.
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text.str());
  } catch (const std::exception& e) {
    throw ModelError(urdf.string() + ": " + e.what());
  }
  if (!model) throw ModelError(urdf.string() + ": cannot parse the URDF");
  return model;
}

}  // namespace

std::vector<LinkDrawing> robotDrawing(const RobotModel& robot, const std::filesystem::path& urdf,
                                      MeshPool& meshes) {
  const urdf::ModelInterfaceSharedPtr model = readUrdf(urdf);
  std::map<std::string, std::shared_ptr<TriangleMesh>> cache;
  std::vector<LinkDrawing> out;
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const RobotLink& link = robot.links()[i];
    LinkDrawing drawing;
    drawing.name = link.name;
    drawing.link = static_cast<int>(i);
    const auto found = model->links_.find(link.name);
    if (found != model->links_.end()) {
      for (const auto& visual : found->second->visual_array) {
        if (visual == nullptr || visual->geometry == nullptr) continue;
        std::vector<double> color;
        if (visual->material != nullptr) {
          const auto& c = visual->material->color;
          // A material that names only a texture, or refers to one defined nowhere, comes
          // back black from urdfdom: draw it in the default colour instead.
          if (c.r + c.g + c.b > 0.0f) color = {c.r, c.g, c.b, c.a};
        }
        nlohmann::json shape = meshes.shape(visualShape(*visual, urdf, cache), color);
        if (!shape.is_null()) drawing.shapes.push_back(std::move(shape));
      }
    }
    drawing.from_visual = !drawing.shapes.empty();
    if (!drawing.from_visual) {
      for (const auto& placed : link.collision) {
        nlohmann::json shape = meshes.shape(placed);
        if (!shape.is_null()) drawing.shapes.push_back(std::move(shape));
      }
    }
    if (!drawing.shapes.empty()) out.push_back(std::move(drawing));
  }
  return out;
}

}  // namespace refinery::app::detail::replay
