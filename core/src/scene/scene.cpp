// Scene, SceneBuilder and SceneState: the in-memory model and its checks.
#include "refinery/scene.h"

#include <algorithm>
#include <cmath>

#include "refinery/error.h"
#include "refinery/robot_state.h"

namespace refinery {

namespace {

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

/// Lowest point of a shape below its frame origin when upright (frame z up).
double bottomOffset(const Shape& shape) {
  switch (shape.type) {
    case Shape::Type::Box: return 0.5 * shape.box_size.z();
    case Shape::Type::Sphere: return shape.radius;
    case Shape::Type::Cylinder: return 0.5 * shape.length;
    case Shape::Type::Mesh: {
      double lowest = 0.0;
      bool first = true;
      for (const auto& v : shape.mesh->vertices) {
        if (first || v.z() < lowest) lowest = v.z();
        first = false;
      }
      return -lowest;
    }
  }
  return 0.0;
}

void checkShape(const std::string& body, const Shape& s) {
  const std::string where = "scene body '" + body + "': " + toString(s.type) + " ";
  switch (s.type) {
    case Shape::Type::Box:
      if (!positiveFinite(s.box_size.x()) || !positiveFinite(s.box_size.y()) ||
          !positiveFinite(s.box_size.z()))
        throw ConfigError(where + "sizes must be positive and finite");
      break;
    case Shape::Type::Sphere:
      if (!positiveFinite(s.radius))
        throw ConfigError(where + "radius must be positive and finite");
      break;
    case Shape::Type::Cylinder:
      if (!positiveFinite(s.radius) || !positiveFinite(s.length))
        throw ConfigError(where + "radius and height must be positive and finite");
      break;
    case Shape::Type::Mesh:
      if (!s.mesh || s.mesh->vertices.empty()) throw ConfigError(where + "is empty");
      break;
  }
}

void checkPose(const std::string& what, const Pose& pose) {
  if (!pose.matrix().allFinite()) throw ConfigError(what + ": pose is not finite");
}

}  // namespace

const char* toString(BodyKind kind) {
  switch (kind) {
    case BodyKind::Table: return "table";
    case BodyKind::Movable: return "movable";
    case BodyKind::Fixed: return "fixed";
  }
  return "unknown";
}

bool SceneRegion::contains(const Eigen::Vector3d& point, double tolerance) const {
  const Eigen::Vector3d local = pose.inverse() * point;
  return std::abs(local.z()) <= tolerance && std::abs(local.x()) <= 0.5 * size.x() + tolerance &&
         std::abs(local.y()) <= 0.5 * size.y() + tolerance;
}

double horizontalRadius(const SceneBody& body) {
  double radius = 0.0;
  for (const auto& placed : body.shapes) {
    const Shape& s = placed.shape;
    double r = 0.0;
    if (s.type == Shape::Type::Cylinder || s.type == Shape::Type::Sphere) r = s.radius;
    if (s.type == Shape::Type::Box) r = 0.5 * std::max(s.box_size.x(), s.box_size.y());
    if (s.type == Shape::Type::Mesh && s.mesh) {
      for (const auto& v : s.mesh->vertices) r = std::max(r, (placed.origin * v).head<2>().norm());
    }
    radius = std::max(radius, r + placed.origin.translation().head<2>().norm());
  }
  return radius;
}

SceneBody makeTable(const std::string& name, const TableSpec& spec, const Pose& floor_pose) {
  if (!positiveFinite(spec.top.x()) || !positiveFinite(spec.top.y()) ||
      !positiveFinite(spec.thickness) || !positiveFinite(spec.height) ||
      !positiveFinite(spec.leg_width))
    throw ConfigError("table '" + name +
                      "': top, thickness, height and leg_width must be positive and finite");
  if (2.0 * spec.leg_width > std::min(spec.top.x(), spec.top.y()))
    throw ConfigError("table '" + name + "': leg_width is wider than half the top");
  SceneBody table;
  table.name = name;
  table.kind = BodyKind::Table;
  table.pose = floor_pose;
  PlacedShape top;
  top.shape = Shape::box(spec.top.x(), spec.top.y(), spec.thickness);
  top.origin.translation() = Eigen::Vector3d(0, 0, spec.height + 0.5 * spec.thickness);
  table.shapes.push_back(top);
  const double lx = 0.5 * (spec.top.x() - spec.leg_width);
  const double ly = 0.5 * (spec.top.y() - spec.leg_width);
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      PlacedShape leg;
      leg.shape = Shape::box(spec.leg_width, spec.leg_width, spec.height);
      leg.origin.translation() = Eigen::Vector3d(sx * lx, sy * ly, 0.5 * spec.height);
      table.shapes.push_back(leg);
    }
  }
  Surface surface;
  surface.origin.translation() = Eigen::Vector3d(0, 0, spec.height + spec.thickness);
  surface.size = spec.top;
  table.surface = surface;
  return table;
}

int Scene::bodyIndex(const std::string& name) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].name == name) return static_cast<int>(i);
  return -1;
}

const SceneBody& Scene::body(const std::string& name) const {
  const int i = bodyIndex(name);
  if (i < 0) {
    std::vector<std::string> names;
    for (const auto& b : bodies_) names.push_back(b.name);
    throw ConfigError("the scene has no body named '" + name + "' (bodies: " + joinNames(names) +
                      ")");
  }
  return bodies_[static_cast<std::size_t>(i)];
}

const SceneRegion* Scene::findRegion(const std::string& name) const {
  for (const auto& r : regions_)
    if (r.name == name) return &r;
  return nullptr;
}

const SceneRegion& Scene::region(const std::string& name) const {
  if (const SceneRegion* r = findRegion(name)) return *r;
  std::vector<std::string> names;
  for (const auto& r : regions_) names.push_back(r.name);
  throw ConfigError("the scene has no region named '" + name + "' (regions: " + joinNames(names) +
                    ")");
}

std::vector<std::string> Scene::bodyNames(BodyKind kind) const {
  std::vector<std::string> out;
  for (const auto& b : bodies_)
    if (b.kind == kind) out.push_back(b.name);
  return out;
}

// --- SceneBuilder ---------------------------------------------------------------------

SceneBuilder::SceneBuilder() : scene_(new Scene()) {}

void SceneBuilder::checkName(const std::string& name) const {
  if (name.empty()) throw ConfigError("scene: a body or region needs a non-empty name");
  if (scene_->bodyIndex(name) >= 0 || scene_->findRegion(name) != nullptr)
    throw ConfigError("scene: duplicate name '" + name + "'");
}

const SceneBody* SceneBuilder::findBody(const std::string& name) const {
  const int i = scene_->bodyIndex(name);
  return i < 0 ? nullptr : &scene_->bodies_[static_cast<std::size_t>(i)];
}

SceneBuilder& SceneBuilder::addTable(const std::string& name, const TableSpec& spec,
                                     const Pose& floor_pose) {
  return addBody(makeTable(name, spec, floor_pose));
}

SceneBuilder& SceneBuilder::addMovable(const std::string& name, const Shape& shape,
                                       const Pose& pose) {
  SceneBody b;
  b.name = name;
  b.kind = BodyKind::Movable;
  b.shapes.push_back(PlacedShape{shape, Pose::Identity()});
  b.pose = pose;
  return addBody(std::move(b));
}

SceneBuilder& SceneBuilder::addFixed(const std::string& name, const Shape& shape,
                                     const Pose& pose) {
  SceneBody b;
  b.name = name;
  b.kind = BodyKind::Fixed;
  b.shapes.push_back(PlacedShape{shape, Pose::Identity()});
  b.pose = pose;
  return addBody(std::move(b));
}

SceneBuilder& SceneBuilder::addBody(SceneBody body) {
  checkName(body.name);
  if (body.shapes.empty()) throw ConfigError("scene body '" + body.name + "' has no shapes");
  for (const auto& s : body.shapes) {
    checkShape(body.name, s.shape);
    checkPose("scene body '" + body.name + "' shape", s.origin);
  }
  checkPose("scene body '" + body.name + "'", body.pose);
  if (body.shapes.size() == 1 && body.bottom_offset == 0.0 && body.kind != BodyKind::Table)
    body.bottom_offset =
        bottomOffset(body.shapes[0].shape) - body.shapes[0].origin.translation().z();
  scene_->bodies_.push_back(std::move(body));
  return *this;
}

Pose SceneBuilder::poseOn(const std::string& table, const Shape& shape, double x, double y,
                          double yaw) const {
  const SceneBody* t = findBody(table);
  if (t == nullptr || !t->surface)
    throw ConfigError("scene: '" + table + "' is not a table (nothing to stand on)");
  checkShape("on " + table, shape);
  const Pose surface = t->pose * t->surface->origin;
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, surface.translation().z() + bottomOffset(shape));
  return pose;
}

SceneBuilder& SceneBuilder::addRegion(SceneRegion region) {
  checkName(region.name);
  if (!positiveFinite(region.size.x()) || !positiveFinite(region.size.y()))
    throw ConfigError("scene region '" + region.name + "': size must be positive and finite");
  checkPose("scene region '" + region.name + "'", region.pose);
  if (!region.color.allFinite() || (region.color.array() < 0.0).any() ||
      (region.color.array() > 1.0).any())
    throw ConfigError("scene region '" + region.name + "': color components must be in [0, 1]");
  if (!region.on.empty() && findBody(region.on) == nullptr)
    throw ConfigError("scene region '" + region.name + "': no body named '" + region.on + "'");
  scene_->regions_.push_back(std::move(region));
  return *this;
}

SceneBuilder& SceneBuilder::addRegionOn(const std::string& name, const std::string& table, double x,
                                        double y, const Eigen::Vector2d& size, double yaw) {
  const SceneBody* t = findBody(table);
  if (t == nullptr || !t->surface)
    throw ConfigError("scene region '" + name + "': '" + table + "' is not a table");
  SceneRegion r;
  r.name = name;
  r.on = table;
  r.size = size;
  r.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.pose.translation() = Eigen::Vector3d(x, y, (t->pose * t->surface->origin).translation().z());
  return addRegion(std::move(r));
}

SceneBuilder& SceneBuilder::setRobotInit(SceneRobotInit init) {
  if (init.base && !init.base->allFinite()) throw ConfigError("scene robot: base is not finite");
  if (init.torso && !std::isfinite(*init.torso))
    throw ConfigError("scene robot: torso is not finite");
  for (const auto& [joint, value] : init.joints)
    if (!std::isfinite(value))
      throw ConfigError("scene robot: joint '" + joint + "' is not finite");
  scene_->robot_ = std::move(init);
  return *this;
}

SceneBuilder& SceneBuilder::setSourceFile(std::filesystem::path file) {
  scene_->source_ = std::move(file);
  return *this;
}

std::shared_ptr<const Scene> SceneBuilder::build() const {
  return std::shared_ptr<const Scene>(new Scene(*scene_));
}

// --- SceneState -----------------------------------------------------------------------

SceneState::SceneState(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {
  if (!scene_) throw Error("SceneState: null scene");
  for (const auto& b : scene_->bodies()) poses_.push_back(b.pose);
  attachments_.resize(poses_.size());
}

std::size_t SceneState::index(const std::string& body) const {
  const int i = scene_->bodyIndex(body);
  if (i < 0) scene_->body(body);  // throws, listing the bodies
  return static_cast<std::size_t>(i);
}

const Pose& SceneState::pose(const std::string& body) const {
  return poses_[index(body)];
}

void SceneState::setPose(const std::string& object, const Pose& pose) {
  const std::size_t i = index(object);
  const SceneBody& b = scene_->bodies()[i];
  if (b.kind != BodyKind::Movable)
    throw Error("scene body '" + object + "' is a " + toString(b.kind) + " body and cannot move");
  if (!pose.matrix().allFinite()) throw Error("scene body '" + object + "': pose is not finite");
  poses_[i] = pose;
}

void SceneState::attach(const std::string& object, const std::string& link,
                        const Pose& link_T_object) {
  const std::size_t i = index(object);
  const SceneBody& b = scene_->bodies()[i];
  if (b.kind != BodyKind::Movable)
    throw Error("scene body '" + object + "' is a " + toString(b.kind) +
                " body and cannot be picked up");
  if (link.empty()) throw Error("scene body '" + object + "': attach needs a link name");
  attachments_[i] = Attachment{link, link_T_object};
}

void SceneState::detach(const std::string& object, const Pose& world_pose) {
  const std::size_t i = index(object);
  if (!attachments_[i]) throw Error("scene body '" + object + "' is not attached");
  attachments_[i].reset();
  setPose(object, world_pose);
}

const SceneState::Attachment* SceneState::attachment(const std::string& object) const {
  const auto& a = attachments_[index(object)];
  return a ? &*a : nullptr;
}

std::string SceneState::heldBy(const std::string& link) const {
  for (std::size_t i = 0; i < attachments_.size(); ++i)
    if (attachments_[i] && attachments_[i]->link == link) return scene_->bodies()[i].name;
  return {};
}

}  // namespace refinery
