#pragma once
/// @file
/// Scenes: the immutable description of a tabletop world (tables, movable objects, fixed
/// obstacles, named regions, the robot's initial state), read from YAML or built in code
/// with SceneBuilder, plus the mutable SceneState (where objects are now, which are held).
///
/// The YAML format (every key is checked; an unknown one is a ConfigError naming
/// file:line and listing the valid keys). Lengths in metres, angles in radians; a
/// `position` is world x y z, or x y when `on:` names the table the thing rests on (z is
/// then the table's top surface, plus half the object's height for objects).
///
/// ```yaml
/// tables:
///   - name: table
///     position: [1.0, 0.0]        # floor point under the top's centre
///     yaw: 0.0                    # optional
///     top: [0.65, 1.5]            # top extents along the table's x and y
///     thickness: 0.2              # of the top
///     height: 0.6                 # of the legs (the top surface is at height + thickness)
///     leg_width: 0.05             # optional
/// objects:                        # movable
///   - name: can1
///     shape: {type: cylinder, radius: 0.05, height: 0.25}
///     on: table
///     position: [1.0, 0.0]
///   - name: box1
///     shape: {type: box, size: [0.1, 0.1, 0.2]}
///     position: [1.0, 0.3, 0.9]
///     rpy: [0, 0, 0.5]            # or yaw: 0.5
///   - name: mug
///     shape: {type: mesh, file: meshes/mug.stl, scale: 1.0}   # file relative to the scene file
///     on: table
///     position: [1.1, 0.2]
/// obstacles:                      # fixed: never moved (same keys as objects)
///   - name: post1
///     shape: {type: cylinder, radius: 0.02, height: 0.4}
///     on: table
///     position: [1.2, -0.3]
/// regions:                        # e.g. putdown targets; drawn as coloured rectangles
///   - name: putdown1
///     on: table
///     position: [1.1, -0.4]
///     size: [0.15, 0.15]
///     yaw: 0.0                    # optional
///     color: [1, 0, 0, 1]         # optional, RGBA, red by default
/// robot:                          # the initial state, all optional
///   base: [0.0, 0.0, 0.0]         # x, y, theta of the planar base joint (or of the
///   base_group: base              #   three variables of this group when there is none)
///   torso: 0.3                    # value of `torso_joint`
///   torso_joint: JOINT            # optional; default: the SRDF group `torso`'s one joint
///   group_states: {right_arm: tuck}   # SRDF group_state per group, applied first
///   joints: {r_elbow_flex_joint: -1.0} # then single joint values
/// ```

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery {

class CollisionWorld;
class RobotState;

/// What a scene body is for. Tables and fixed obstacles never move; movable objects can
/// be picked up.
enum class BodyKind { Table, Movable, Fixed };

/// "table", "movable" or "fixed".
const char* toString(BodyKind kind);

/// A horizontal supporting surface of a body (a table top), in the body's frame.
struct Surface {
  Pose origin = Pose::Identity();                  ///< centre of the surface, z pointing up
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  ///< extents along origin's x and y
};

struct SceneBody {
  std::string name;
  BodyKind kind = BodyKind::Movable;
  std::vector<PlacedShape> shapes;  ///< in the body's frame
  Pose pose = Pose::Identity();     ///< initial world pose of the body frame
  std::optional<Surface> surface;   ///< tables: the top
  /// Height of the body's lowest point below its frame (objects rest at frame z =
  /// surface + this), e.g. half the height of an upright cylinder.
  double bottom_offset = 0.0;
};

/// A named rectangle in the world, e.g. where an object is to be put down.
struct SceneRegion {
  std::string name;
  std::string on;                ///< the body it lies on ("" when free-standing)
  Pose pose = Pose::Identity();  ///< centre, z up
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  Eigen::Vector4d color = Eigen::Vector4d(1.0, 0.0, 0.0, 1.0);  ///< RGBA, red by default
  /// Whether a world point lies in the rectangle (within `tolerance` of its plane).
  bool contains(const Eigen::Vector3d& point, double tolerance = 1e-3) const;
};

/// The robot's initial state as the scene gives it.
struct SceneRobotInit {
  std::optional<Eigen::Vector3d> base;  ///< x, y, theta
  /// Without a planar base joint, the group whose three variables are x, y, theta.
  std::string base_group = "base";
  std::optional<double> torso;
  /// "": the one variable of the robot's SRDF group `torso`.
  std::string torso_joint;
  std::vector<std::pair<std::string, std::string>> group_states;  ///< (group, state)
  std::vector<std::pair<std::string, double>> joints;             ///< (joint/variable, value)
};

/// Dimensions of a table as the YAML gives them.
struct TableSpec {
  Eigen::Vector2d top = Eigen::Vector2d(0.65, 1.5);
  double thickness = 0.2;
  double height = 0.6;  ///< legs
  double leg_width = 0.05;
};

/// A table body: the top box on four legs, its frame on the floor under the top's centre.
SceneBody makeTable(const std::string& name, const TableSpec& spec, const Pose& floor_pose);

/// How far a body's surface reaches from the vertical axis through its frame: the largest
/// horizontal extent of its shapes (a box's half side, a cylinder's or sphere's radius, a
/// mesh's farthest vertex) plus each shape's horizontal offset from the frame.
double horizontalRadius(const SceneBody& body);

class Scene {
 public:
  /// Reads a scene file. Throws ConfigError naming file:line for any bad key or value.
  static std::shared_ptr<const Scene> load(const std::filesystem::path& file);
  /// Reads a parsed scene; `file` is for messages and resolves relative mesh paths.
  static std::shared_ptr<const Scene> fromYaml(const YAML::Node& root,
                                               const std::filesystem::path& file);

  const std::vector<SceneBody>& bodies() const { return bodies_; }
  const std::vector<SceneRegion>& regions() const { return regions_; }
  const SceneRobotInit& robotInit() const { return robot_; }
  /// The file it was read from ("" when built in code).
  const std::filesystem::path& sourceFile() const { return source_; }

  /// -1 when there is none.
  int bodyIndex(const std::string& name) const;
  /// Throws ConfigError listing the bodies when there is none by that name.
  const SceneBody& body(const std::string& name) const;
  const SceneRegion* findRegion(const std::string& name) const;
  /// Throws ConfigError listing the regions when there is none by that name.
  const SceneRegion& region(const std::string& name) const;
  /// Names of the bodies of one kind, in scene order.
  std::vector<std::string> bodyNames(BodyKind kind) const;

  /// Sets the robot's initial state: SRDF group states, then joints, then base and torso.
  /// Throws ModelError/ConfigError when the robot lacks a named group, state or joint, or
  /// when `base` is given and the robot has no planar base joint.
  void applyRobotInit(RobotState& state) const;

 private:
  friend class SceneBuilder;
  Scene() = default;
  std::vector<SceneBody> bodies_;
  std::vector<SceneRegion> regions_;
  SceneRobotInit robot_;
  std::filesystem::path source_;
};

/// Builds a Scene in code (scenario generators) with the same checks as the YAML reader:
/// duplicate names, non-positive or non-finite sizes, bad poses throw ConfigError.
class SceneBuilder {
 public:
  SceneBuilder();
  /// `floor_pose` is the floor point under the top's centre (its z is usually 0).
  SceneBuilder& addTable(const std::string& name, const TableSpec& spec, const Pose& floor_pose);
  SceneBuilder& addMovable(const std::string& name, const Shape& shape, const Pose& pose);
  SceneBuilder& addFixed(const std::string& name, const Shape& shape, const Pose& pose);
  /// Any body (several shapes, a custom surface).
  SceneBuilder& addBody(SceneBody body);
  /// Places `shape` upright on the top of table `table` at world (x, y), turned by yaw.
  Pose poseOn(const std::string& table, const Shape& shape, double x, double y,
              double yaw = 0.0) const;
  SceneBuilder& addRegion(SceneRegion region);
  /// A region on table `table`'s top, centred at world (x, y).
  SceneBuilder& addRegionOn(const std::string& name, const std::string& table, double x, double y,
                            const Eigen::Vector2d& size, double yaw = 0.0);
  SceneBuilder& setRobotInit(SceneRobotInit init);
  SceneBuilder& setSourceFile(std::filesystem::path file);
  /// The scene so far (the builder can go on).
  std::shared_ptr<const Scene> build() const;

  /// The body built so far by that name, or null.
  const SceneBody* findBody(const std::string& name) const;

 private:
  void checkName(const std::string& name) const;
  std::unique_ptr<Scene> scene_;
};

/// Where a scene's objects are now and which are held. Copyable value; one per search node.
class SceneState {
 public:
  struct Attachment {
    std::string link;
    Pose link_T_object = Pose::Identity();
  };

  /// Every body at its initial pose, nothing attached.
  explicit SceneState(std::shared_ptr<const Scene> scene);

  const Scene& scene() const { return *scene_; }
  const std::shared_ptr<const Scene>& scenePtr() const { return scene_; }

  /// World pose of a body (for an attached object: where it was when last placed or
  /// attached; use worldPose() with the robot's state for where it is now).
  const Pose& pose(const std::string& body) const;
  /// Moves a movable object. Throws Error for tables and fixed obstacles.
  void setPose(const std::string& object, const Pose& pose);

  /// Attaches a movable object to a robot link.
  void attach(const std::string& object, const std::string& link, const Pose& link_T_object);
  /// Detaches it and leaves it at `world_pose`.
  void detach(const std::string& object, const Pose& world_pose);
  /// Null when the body is not attached.
  const Attachment* attachment(const std::string& object) const;
  /// Name of the object attached to `link`, or "" when none.
  std::string heldBy(const std::string& link) const;

  /// The object's world pose given the robot's state (follows the link when attached).
  Pose worldPose(const std::string& body, const RobotState* robot) const;

 private:
  std::size_t index(const std::string& body) const;
  std::shared_ptr<const Scene> scene_;
  std::vector<Pose> poses_;
  std::vector<std::optional<Attachment>> attachments_;
};

/// Adds every body of the scene to `world` at its pose in `state` (bodies are named as in
/// the scene; none may be in the world yet) and attaches the attached ones (the world must
/// then have the robot; set its robot state first so that they land where they are held).
void populateCollisionWorld(const SceneState& state, CollisionWorld& world);

}  // namespace refinery
