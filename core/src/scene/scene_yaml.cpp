// Reading scene files (the format is documented in refinery/scene.h). Every mapping goes
// through a ConfigReader, so an unknown key names file:line and lists the valid keys; the
// values are checked here with the same located messages.
#include <cmath>

#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/mesh_io.h"
#include "refinery/scene.h"

namespace refinery {

namespace {

std::string indexed(const std::string& list, std::size_t i) {
  return list + "[" + std::to_string(i) + "]";
}

/// A list of exactly one of `sizes` finite numbers.
std::vector<double> readNumbers(ConfigReader& reader, const std::string& key,
                                std::initializer_list<std::size_t> sizes, bool required) {
  if (!reader.has(key)) {
    if (required) reader.fail("missing required key '" + key + "'");
    reader.allow(key);
    return {};
  }
  const auto values = reader.get<std::vector<double>>(key, {});
  bool size_ok = false;
  std::string expected;
  for (std::size_t n : sizes) {
    size_ok = size_ok || values.size() == n;
    expected += (expected.empty() ? "" : " or ") + std::to_string(n);
  }
  if (!size_ok)
    reader.failAt(
        key, "expected a list of " + expected + " numbers, got " + std::to_string(values.size()));
  for (double v : values)
    if (!std::isfinite(v)) reader.failAt(key, "values must be finite numbers");
  return values;
}

void requirePositive(ConfigReader& reader, const std::string& key, const std::vector<double>& v) {
  for (double x : v)
    if (!(x > 0.0)) reader.failAt(key, "sizes must be > 0");
}

double readAngle(ConfigReader& reader, const std::string& key, double fallback) {
  const double v = reader.get<double>(key, fallback);
  if (!std::isfinite(v)) reader.failAt(key, "must be a finite number");
  return v;
}

Shape readShape(ConfigReader& parent, const std::filesystem::path& dir) {
  if (!parent.has("shape")) parent.fail("missing required key 'shape'");
  ConfigReader reader = parent.childReader("shape");
  const std::string type = reader.getChoice("type", "", {"box", "cylinder", "sphere", "mesh"});
  Shape shape;
  if (type == "box") {
    const auto size = readNumbers(reader, "size", {3}, true);
    requirePositive(reader, "size", size);
    shape = Shape::box(size[0], size[1], size[2]);
  } else if (type == "cylinder") {
    const double r = reader.getPositive("radius", 0.0);
    const double h = reader.getPositive("height", 0.0);
    if (!reader.has("radius") || !reader.has("height"))
      reader.fail("a cylinder needs 'radius' and 'height'");
    shape = Shape::cylinder(r, h);
  } else if (type == "sphere") {
    if (!reader.has("radius")) reader.fail("a sphere needs 'radius'");
    shape = Shape::sphere(reader.getPositive("radius", 0.0));
  } else {
    const std::filesystem::path file = reader.getPath("file", dir, true);
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    const YAML::Node s = reader.node()["scale"];
    if (s.IsDefined() && s.IsScalar()) {
      scale.setConstant(reader.getPositive("scale", 1.0));
    } else if (s.IsDefined()) {
      const auto v = readNumbers(reader, "scale", {3}, true);
      requirePositive(reader, "scale", v);
      scale = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    try {
      shape = Shape::fromMesh(loadMesh(file, scale));
    } catch (const Error& e) {
      reader.failAt("file", e.what());
    }
  }
  reader.finish();
  return shape;
}

Eigen::Matrix3d readRotation(ConfigReader& reader) {
  reader.allow("rpy");  // listed among the valid keys when neither is given
  reader.allow("yaw");
  if (reader.has("rpy") && reader.has("yaw")) reader.fail("give either 'rpy' or 'yaw', not both");
  if (reader.has("rpy")) {
    const auto rpy = readNumbers(reader, "rpy", {3}, true);
    return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
  return Eigen::AngleAxisd(readAngle(reader, "yaw", 0.0), Eigen::Vector3d::UnitZ())
      .toRotationMatrix();
}

/// The height of the top surface of table `name`, for things placed `on:` it.
double surfaceHeight(ConfigReader& reader, const SceneBuilder& builder, const std::string& name) {
  const SceneBody* table = builder.findBody(name);
  if (table == nullptr || !table->surface)
    reader.failAt("on", "'" + name + "' is not a table of this scene (tables come first)");
  return (table->pose * table->surface->origin).translation().z();
}

void readObjects(const YAML::Node& list, const std::string& key, BodyKind kind,
                 const std::string& file, const std::filesystem::path& dir, SceneBuilder& builder) {
  if (!list.IsDefined() || list.IsNull()) return;
  if (!list.IsSequence())
    throw ConfigError(nodeLocation(file, list) + ": " + key + ": expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ConfigReader reader(list[i], file, indexed(key, i));
    if (!list[i].IsMap()) reader.fail("expected a mapping");
    const std::string name = reader.require<std::string>("name");
    const Shape shape = readShape(reader, dir);
    const std::string on = reader.get<std::string>("on", "");
    const auto position = readNumbers(reader, "position", {on.empty() ? 3u : 2u}, true);
    Pose pose = Pose::Identity();
    pose.linear() = readRotation(reader);
    if (on.empty()) {
      pose.translation() = Eigen::Vector3d(position[0], position[1], position[2]);
    } else {
      // Resting on the top: the shape's lowest point on the surface, so it must stand upright.
      surfaceHeight(reader, builder, on);  // a located error when `on` is not a table
      if (!(pose.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-9))
        reader.failAt("rpy",
                      "an object placed 'on' a table must stand upright (use yaw, or "
                      "drop 'on' and give position: [x, y, z])");
      const Pose upright = builder.poseOn(on, shape, position[0], position[1]);
      pose.translation() = upright.translation();
    }
    reader.finish();
    SceneBody body;
    body.name = name;
    body.kind = kind;
    body.shapes.push_back(PlacedShape{shape, Pose::Identity()});
    body.pose = pose;
    try {
      builder.addBody(std::move(body));
    } catch (const ConfigError& e) {
      reader.failAt("name", e.what());
    }
  }
}

void readTables(const YAML::Node& list, const std::string& file, SceneBuilder& builder) {
  if (!list.IsDefined() || list.IsNull()) return;
  if (!list.IsSequence()) throw ConfigError(nodeLocation(file, list) + ": tables: expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ConfigReader reader(list[i], file, indexed("tables", i));
    if (!list[i].IsMap()) reader.fail("expected a mapping");
    const std::string name = reader.require<std::string>("name");
    const auto position = readNumbers(reader, "position", {2, 3}, true);
    TableSpec spec;
    const auto top = readNumbers(reader, "top", {2}, false);
    if (!top.empty()) {
      requirePositive(reader, "top", top);
      spec.top = Eigen::Vector2d(top[0], top[1]);
    }
    spec.thickness = reader.getPositive("thickness", spec.thickness);
    spec.height = reader.getPositive("height", spec.height);
    spec.leg_width = reader.getPositive("leg_width", spec.leg_width);
    Pose pose = Pose::Identity();
    pose.linear() = Eigen::AngleAxisd(readAngle(reader, "yaw", 0.0), Eigen::Vector3d::UnitZ())
                        .toRotationMatrix();
    pose.translation() =
        Eigen::Vector3d(position[0], position[1], position.size() == 3 ? position[2] : 0.0);
    reader.finish();
    try {
      builder.addTable(name, spec, pose);
    } catch (const ConfigError& e) {
      reader.failAt("name", e.what());
    }
  }
}

void readRegions(const YAML::Node& list, const std::string& file, SceneBuilder& builder) {
  if (!list.IsDefined() || list.IsNull()) return;
  if (!list.IsSequence())
    throw ConfigError(nodeLocation(file, list) + ": regions: expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ConfigReader reader(list[i], file, indexed("regions", i));
    if (!list[i].IsMap()) reader.fail("expected a mapping");
    SceneRegion region;
    region.name = reader.require<std::string>("name");
    region.on = reader.get<std::string>("on", "");
    const auto position = readNumbers(reader, "position", {region.on.empty() ? 3u : 2u}, true);
    const auto size = readNumbers(reader, "size", {2}, true);
    requirePositive(reader, "size", size);
    region.size = Eigen::Vector2d(size[0], size[1]);
    region.pose.linear() =
        Eigen::AngleAxisd(readAngle(reader, "yaw", 0.0), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    const double z = region.on.empty() ? position[2] : surfaceHeight(reader, builder, region.on);
    region.pose.translation() = Eigen::Vector3d(position[0], position[1], z);
    const auto color = readNumbers(reader, "color", {3, 4}, false);
    if (!color.empty()) {
      for (double c : color)
        if (c < 0.0 || c > 1.0) reader.failAt("color", "components must be in [0, 1]");
      region.color =
          Eigen::Vector4d(color[0], color[1], color[2], color.size() == 4 ? color[3] : 1.0);
    }
    reader.finish();
    try {
      builder.addRegion(std::move(region));
    } catch (const ConfigError& e) {
      reader.failAt("name", e.what());
    }
  }
}

SceneRobotInit readRobot(ConfigReader reader) {
  SceneRobotInit init;
  if (!reader.node().IsDefined() || reader.node().IsNull()) return init;
  const auto base = readNumbers(reader, "base", {3}, false);
  if (!base.empty()) init.base = Eigen::Vector3d(base[0], base[1], base[2]);
  if (reader.has("torso")) {
    const double torso = reader.get<double>("torso", 0.0);
    if (!std::isfinite(torso)) reader.failAt("torso", "must be a finite number");
    init.torso = torso;
  }
  init.torso_joint = reader.get<std::string>("torso_joint", init.torso_joint);
  init.base_group = reader.get<std::string>("base_group", init.base_group);
  ConfigReader states = reader.childReader("group_states");
  if (states.node().IsMap()) {
    for (const auto& item : states.node()) {
      const std::string group = states.keyText(item.first);
      init.group_states.emplace_back(group, states.get<std::string>(group, ""));
    }
  }
  ConfigReader joints = reader.childReader("joints");
  if (joints.node().IsMap()) {
    for (const auto& item : joints.node()) {
      const std::string joint = joints.keyText(item.first);
      const double value = joints.get<double>(joint, 0.0);
      if (!std::isfinite(value)) joints.failAt(joint, "must be a finite number");
      init.joints.emplace_back(joint, value);
    }
  }
  reader.finish();
  return init;
}

}  // namespace

std::shared_ptr<const Scene> Scene::fromYaml(const YAML::Node& root,
                                             const std::filesystem::path& file) {
  const std::string name = file.string();
  ConfigReader reader(root, name, "");
  if (!root.IsMap())
    reader.fail("a scene file must be a mapping (tables, objects, obstacles, regions, robot)");
  const std::filesystem::path dir =
      file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  SceneBuilder builder;
  builder.setSourceFile(file);
  readTables(reader.child("tables"), name, builder);
  readObjects(reader.child("objects"), "objects", BodyKind::Movable, name, dir, builder);
  readObjects(reader.child("obstacles"), "obstacles", BodyKind::Fixed, name, dir, builder);
  readRegions(reader.child("regions"), name, builder);
  builder.setRobotInit(readRobot(reader.childReader("robot")));
  // An unknown key may be a typo or the problem's (a domain's goal written into the
  // scene): the message says both. Which keys a problem has is the domain's business, so
  // none is named here.
  reader.finish([](const std::string& key) {
    return "; if it is the problem's, such as its goal, it goes in the run config's problem: "
           "{scene: FILE, " +
           key + ": ...}, see docs/scenes.md";
  });
  return builder.build();
}

std::shared_ptr<const Scene> Scene::load(const std::filesystem::path& file) {
  return fromYaml(loadYamlFile(file), file);
}

}  // namespace refinery
