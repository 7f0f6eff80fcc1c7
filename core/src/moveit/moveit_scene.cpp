// Reading a moveit_msgs/PlanningScene YAML into a Scene of fixed bodies (moveit_yaml.h).
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "moveit_read.h"
#include "refinery/error.h"
#include "refinery/robot_model.h"

namespace refinery {

using moveit_detail::listAt;
using moveit_detail::message;
using moveit_detail::refuseIfSet;

namespace {

/// Where each frame an object may name is in the planning frame.
class Frames {
 public:
  Frames(const RobotModel* robot, const JointValues& joints) {
    frames_[""] = Pose::Identity();
    frames_["world"] = Pose::Identity();
    frames_["/world"] = Pose::Identity();
    if (robot == nullptr) return;
    Eigen::VectorXd q = robot->defaultPositions();
    for (const auto& [name, value] : joints) q[robot->variableIndex(name)] = value;
    std::vector<Pose> poses;
    robot->forwardKinematics(q, poses);
    for (std::size_t i = 0; i < poses.size(); ++i) frames_[robot->links()[i].name] = poses[i];
  }
  const Pose* find(const std::string& name) const {
    const auto it = frames_.find(name);
    return it == frames_.end() ? nullptr : &it->second;
  }
  void add(const std::string& name, const Pose& pose) { frames_[name] = pose; }

 private:
  std::map<std::string, Pose> frames_;
};

/// The frame a message's header names, in the planning frame.
Pose headerFrame(ConfigReader& reader, const Frames& frames) {
  if (!reader.has("header")) {
    reader.allow("header");
    return Pose::Identity();
  }
  ConfigReader header =
      message(reader.child("header"), reader.file(), reader.qualified("header"), {"stamp", "seq"});
  const std::string frame = header.get<std::string>("frame_id", "");
  header.finish();
  const Pose* pose = frames.find(frame);
  if (pose == nullptr) {
    header.failAt("frame_id", "no frame '" + frame +
                                  "': not the planning frame (world, the robot's root link), a "
                                  "fixed frame or a link of the robot");
  }
  return *pose;
}

void readFixedFrames(ConfigReader& scene, Frames& frames) {
  const auto transforms = listAt(scene, "fixed_frame_transforms");
  for (std::size_t i = 0; i < transforms.size(); ++i) {
    ConfigReader t =
        message(transforms[i], scene.file(),
                scene.qualified("fixed_frame_transforms") + "[" + std::to_string(i) + "]", {});
    const Pose parent = headerFrame(t, frames);
    const std::string child = t.require<std::string>("child_frame_id");
    const Pose transform =
        moveit_detail::readTransform(t.child("transform"), t.file(), t.qualified("transform"));
    t.finish();
    frames.add(child, parent * transform);
  }
}

Shape readPrimitive(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  ConfigReader p = message(node, file, key_path, {"polygon"});
  const YAML::Node type_node = p.child("type");
  if (!type_node.IsDefined() || type_node.IsNull()) p.fail("missing required key 'type'");
  std::string type = type_node.as<std::string>("");
  // shape_msgs/SolidPrimitive numbers its types.
  static const std::map<std::string, std::string> kByNumber = {
      {"1", "box"}, {"2", "sphere"}, {"3", "cylinder"}, {"4", "cone"}};
  if (const auto it = kByNumber.find(type); it != kByNumber.end()) type = it->second;
  for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto dims = p.require<std::vector<double>>("dimensions");
  auto need = [&](std::size_t n, const char* form) {
    if (dims.size() != n)
      p.failAt("dimensions", "a " + type + " has " + std::to_string(n) + " dimensions " + form +
                                 ", got " + std::to_string(dims.size()));
    for (double d : dims)
      if (!std::isfinite(d) || d <= 0.0) p.failAt("dimensions", "must be finite and > 0");
  };
  Shape shape;
  if (type == "box") {
    need(3, "[x, y, z]");
    shape = Shape::box(dims[0], dims[1], dims[2]);
  } else if (type == "sphere") {
    need(1, "[radius]");
    shape = Shape::sphere(dims[0]);
  } else if (type == "cylinder") {
    need(2, "[height, radius]");
    shape = Shape::cylinder(dims[1], dims[0]);
  } else if (type == "cone") {
    p.failAt("type", "a cone is not supported (box, sphere, cylinder, or a mesh)");
  } else {
    p.failAt("type", "unknown primitive type '" + type_node.as<std::string>("") +
                         "' (box or 1, sphere or 2, cylinder or 3)");
  }
  p.finish();
  return shape;
}

Shape readMesh(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  ConfigReader m = message(node, file, key_path, {});
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = key_path;
  const auto vertices = listAt(m, "vertices");
  for (std::size_t i = 0; i < vertices.size(); ++i)
    mesh->vertices.push_back(moveit_detail::readPoint(
        vertices[i], file, m.qualified("vertices") + "[" + std::to_string(i) + "]"));
  const auto triangles = listAt(m, "triangles");
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    ConfigReader t =
        message(triangles[i], file, m.qualified("triangles") + "[" + std::to_string(i) + "]", {});
    const auto index = t.require<std::vector<double>>("vertex_indices");
    if (index.size() != 3) t.failAt("vertex_indices", "expected 3 vertex indices");
    for (double v : index) {
      if (!(v >= 0.0 && v < static_cast<double>(mesh->vertices.size()) && v == std::floor(v)))
        t.failAt("vertex_indices", "index " + std::to_string(v) + " is not one of the " +
                                       std::to_string(mesh->vertices.size()) + " vertices");
    }
    t.finish();
    mesh->triangles.emplace_back(static_cast<int>(index[0]), static_cast<int>(index[1]),
                                 static_cast<int>(index[2]));
  }
  if (mesh->triangles.empty()) m.fail("a mesh needs at least one triangle");
  m.finish();
  return Shape::fromMesh(mesh);
}

/// The shapes of `shapes_key`, each placed by the same index of `poses_key`.
void readPlacedShapes(ConfigReader& object, const std::string& shapes_key,
                      const std::string& poses_key, bool meshes, std::vector<PlacedShape>& out) {
  const auto shapes = listAt(object, shapes_key);
  const auto poses = listAt(object, poses_key);
  if (shapes.size() != poses.size()) {
    object.failAt(poses_key, std::to_string(poses.size()) + " poses for " +
                                 std::to_string(shapes.size()) + " " + shapes_key);
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    const Shape shape =
        meshes ? readMesh(shapes[i], object.file(), object.qualified(shapes_key) + at)
               : readPrimitive(shapes[i], object.file(), object.qualified(shapes_key) + at);
    out.push_back(PlacedShape{
        shape, moveit_detail::readPose(poses[i], object.file(), object.qualified(poses_key) + at)});
  }
}

SceneBody readObject(ConfigReader& object, const Frames& frames) {
  SceneBody body;
  body.kind = BodyKind::Fixed;
  body.name = object.require<std::string>("id");
  if (body.name.empty()) object.failAt("id", "an object needs a name");
  if (object.has("operation")) {
    const std::string op = object.child("operation").as<std::string>("");
    if (op != "0" && op != "ADD" && op != "add")
      object.failAt("operation", "only ADD (0) makes a scene; got '" + op + "'");
  } else {
    object.allow("operation");
  }
  const Pose frame = headerFrame(object, frames);
  const Pose pose =
      object.has("pose")
          ? moveit_detail::readPose(object.child("pose"), object.file(), object.qualified("pose"))
          : (object.allow("pose"), Pose::Identity());
  body.pose = frame * pose;
  readPlacedShapes(object, "primitives", "primitive_poses", /*meshes=*/false, body.shapes);
  readPlacedShapes(object, "meshes", "mesh_poses", /*meshes=*/true, body.shapes);
  refuseIfSet(object, "planes", "infinite planes; give a thin box");
  object.allow("plane_poses");
  if (body.shapes.empty()) object.fail("object '" + body.name + "' has no primitives or meshes");
  object.finish();
  return body;
}

void refuseOctomap(ConfigReader& world) {
  if (!world.has("octomap")) {
    world.allow("octomap");
    return;
  }
  ConfigReader with_pose = message(world.child("octomap"), world.file(), world.qualified("octomap"),
                                   {"header", "origin"});
  if (with_pose.has("octomap")) {
    ConfigReader map =
        message(with_pose.child("octomap"), world.file(), with_pose.qualified("octomap"),
                {"header", "binary", "id", "resolution"});
    refuseIfSet(map, "data", "octomaps; give the obstacles as collision objects");
    map.finish();
  } else {
    with_pose.allow("octomap");
  }
  with_pose.finish();
}

}  // namespace

bool isMoveItScene(const YAML::Node& root) {
  return root.IsMap() && (root["world"].IsDefined() || root["robot_state"].IsDefined() ||
                          root["fixed_frame_transforms"].IsDefined());
}

MoveItScene readMoveItScene(const YAML::Node& root, const std::string& file,
                            const RobotModel* robot) {
  ConfigReader scene = message(root, file, "",
                               {"robot_model_name", "allowed_collision_matrix", "link_padding",
                                "link_scale", "object_colors", "is_diff"});
  MoveItScene out;
  out.name = scene.get<std::string>("name", "");
  if (scene.has("robot_state"))
    out.robot_joints =
        moveit_detail::readRobotState(scene.child("robot_state"), file, "robot_state", robot);
  else
    scene.allow("robot_state");
  Frames frames(robot, out.robot_joints);
  if (robot != nullptr) frames.add(robot->links()[robot->rootLink()].name, Pose::Identity());
  readFixedFrames(scene, frames);

  SceneBuilder builder;
  builder.setSourceFile(file);
  if (scene.has("world")) {
    ConfigReader world = message(scene.child("world"), file, "world", {});
    const auto objects = listAt(world, "collision_objects");
    std::set<std::string> names;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      ConfigReader object =
          message(objects[i], file, "world.collision_objects[" + std::to_string(i) + "]",
                  {"type", "subframe_names", "subframe_poses"});
      SceneBody body = readObject(object, frames);
      if (!names.insert(body.name).second)
        object.failAt("id", "a second object named '" + body.name + "'");
      builder.addBody(std::move(body));
    }
    refuseOctomap(world);
    world.finish();
  } else {
    scene.allow("world");
  }
  scene.finish();
  SceneRobotInit init;
  init.joints = out.robot_joints;
  builder.setRobotInit(init);
  out.scene = builder.build();
  return out;
}

MoveItScene loadMoveItScene(const std::filesystem::path& file, const RobotModel* robot) {
  return readMoveItScene(loadYamlFile(file), file.string(), robot);
}

}  // namespace refinery
