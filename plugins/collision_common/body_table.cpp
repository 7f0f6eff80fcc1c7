#include "body_table.h"

#include <cmath>
#include <optional>
#include <unordered_map>
#include <utility>

#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"

namespace refinery::detail {

namespace {

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

void validateShapes(const std::string& body, const std::vector<PlacedShape>& shapes) {
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Shape& s = shapes[i].shape;
    const std::string where =
        "body '" + body + "' shape " + std::to_string(i) + " (" + toString(s.type) + "): ";
    if (!shapes[i].origin.matrix().allFinite()) throw Error(where + "origin is not finite");
    switch (s.type) {
      case Shape::Type::Box:
        if (!positiveFinite(s.box_size.x()) || !positiveFinite(s.box_size.y()) ||
            !positiveFinite(s.box_size.z()))
          throw Error(where + "box sizes must be positive and finite");
        break;
      case Shape::Type::Sphere:
        if (!positiveFinite(s.radius)) throw Error(where + "radius must be positive and finite");
        break;
      case Shape::Type::Cylinder:
        if (!positiveFinite(s.radius) || !positiveFinite(s.length))
          throw Error(where + "radius and length must be positive and finite");
        break;
      case Shape::Type::Mesh:
        if (!s.mesh || s.mesh->vertices.empty()) throw Error(where + "mesh is empty");
        break;
    }
  }
}

BodyTable::BodyTable(std::shared_ptr<const RobotModel> robot) : robot_(std::move(robot)) {
  if (robot_) {
    RobotState state(robot_);
    link_poses_ = state.linkPoses();
    positions_ = state.positions();
    const auto& links = robot_->links();
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (links[i].collision.empty()) continue;
      Body b;
      b.name = links[i].name;
      b.link = static_cast<int>(i);
      b.shapes = links[i].collision;
      b.pose = link_poses_[i];
      bodies_.push_back(std::move(b));
      changed_at_.push_back(clock_);
    }
  }
  link_body_count_ = bodies_.size();
  rebuildChecked();
}

int BodyTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::size_t BodyTable::require(const std::string& name, const char* what) const {
  const int id = find(name);
  if (id < 0)
    throw Error(std::string(what) + ": no body named '" + name + "' in the collision world");
  return static_cast<std::size_t>(id);
}

bool BodyTable::isLinkName(const std::string& name) const {
  return robot_ && robot_->linkIndex(name) >= 0;
}

std::size_t BodyTable::addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                                 const Pose& pose) {
  if (name.empty()) throw Error("addObject: an object needs a name");
  if (isLinkName(name)) throw Error("addObject: '" + name + "' is the name of a robot link");
  if (find(name) >= 0) throw Error("addObject: there is already an object named '" + name + "'");
  if (!pose.matrix().allFinite()) throw Error("addObject: pose of '" + name + "' is not finite");
  validateShapes(name, shapes);
  Body b;
  b.name = name;
  b.shapes = shapes;
  b.pose = pose;
  bodies_.push_back(std::move(b));
  changed_at_.push_back(++clock_);
  rebuildChecked();
  return bodies_.size() - 1;
}

std::size_t BodyTable::removeObject(const std::string& name) {
  const std::size_t id = require(name, "removeObject");
  if (bodies_[id].isLink()) throw Error("removeObject: '" + name + "' is a robot link");
  bodies_.erase(bodies_.begin() + static_cast<std::ptrdiff_t>(id));
  changed_at_.erase(changed_at_.begin() + static_cast<std::ptrdiff_t>(id));
  ++clock_;
  rebuildChecked();
  return id;
}

std::size_t BodyTable::setObjectPose(const std::string& name, const Pose& pose) {
  const std::size_t id = require(name, "setObjectPose");
  Body& b = bodies_[id];
  if (b.isLink()) throw Error("setObjectPose: '" + name + "' is a robot link");
  if (!pose.matrix().allFinite())
    throw Error("setObjectPose: pose of '" + name + "' is not finite");
  b.pose = pose;
  touch(id);
  // An attached object stays attached, at its new place relative to the link.
  if (b.attached_link >= 0) b.link_T_object = linkPose(b.attached_link).inverse() * pose;
  return id;
}

void BodyTable::setRobotState(const RobotState& state) {
  if (!robot_) throw Error("setRobotState: this collision world was created without a robot");
  if (&state.model() != robot_.get() && state.model().name() != robot_->name())
    throw Error("setRobotState: the state is of robot '" + state.model().name() +
                "', the world's robot is '" + robot_->name() + "'");
  const std::vector<Pose>& poses = state.linkPoses();
  // Only the values are kept (copying every link pose costs more than the rest of this in
  // a tight loop); the poses of links without geometry are recomputed if attach needs one.
  positions_ = state.positions();
  link_poses_valid_ = false;
  // One tick for the whole state; only bodies whose pose really changed take it (a motion
  // planner for one arm leaves most links where they were).
  const std::uint64_t tick = ++clock_;
  const auto assign = [&](std::size_t i, const Pose& pose) {
    if (bodies_[i].pose.matrix() == pose.matrix()) return;
    bodies_[i].pose = pose;
    changed_at_[i] = tick;
  };
  for (std::size_t i = 0; i < link_body_count_; ++i)
    assign(i, poses[static_cast<std::size_t>(bodies_[i].link)]);
  for (std::size_t i = link_body_count_; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (b.attached_link >= 0)
      assign(i, poses[static_cast<std::size_t>(b.attached_link)] * b.link_T_object);
  }
}

std::size_t BodyTable::attach(const std::string& object, const std::string& link,
                              const Pose& link_T_object) {
  const std::size_t id = require(object, "attachObject");
  Body& b = bodies_[id];
  if (b.isLink()) throw Error("attachObject: '" + object + "' is a robot link, not an object");
  const int link_index = robot_ ? robot_->linkIndex(link) : -1;
  if (link_index < 0) throw Error("attachObject: the robot has no link named '" + link + "'");
  if (!link_T_object.matrix().allFinite())
    throw Error("attachObject: link_T_object of '" + object + "' is not finite");
  b.attached_link = link_index;
  b.link_T_object = link_T_object;
  b.pose = linkPose(link_index) * link_T_object;
  touch(id);
  rebuildChecked();
  return id;
}

std::size_t BodyTable::detach(const std::string& object) {
  const std::size_t id = require(object, "detachObject");
  Body& b = bodies_[id];
  if (b.attached_link < 0) throw Error("detachObject: '" + object + "' is not attached");
  b.attached_link = -1;
  b.link_T_object = Pose::Identity();
  touch(id);  // it collides unpadded from now on
  rebuildChecked();
  return id;
}

const Pose& BodyTable::linkPose(int link) {
  if (!link_poses_valid_) {
    robot_->forwardKinematics(positions_, link_poses_);
    link_poses_valid_ = true;
  }
  return link_poses_[static_cast<std::size_t>(link)];
}

std::pair<std::string, std::string> BodyTable::orderedPair(const std::string& a,
                                                           const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

void BodyTable::setAllowed(const std::string& a, const std::string& b, bool allowed) {
  const auto key = orderedPair(a, b);
  // Callers set the same pairs again and again (every state sync); only a change costs
  // the rebuild of the checked-pairs table.
  bool changed = false;
  if (allowed) {
    changed = allowed_.insert(key).second;
    changed = disallowed_.erase(key) > 0 || changed;
  } else {
    changed = allowed_.erase(key) > 0;
    const int la = robot_ ? robot_->linkIndex(a) : -1;
    const int lb = robot_ ? robot_->linkIndex(b) : -1;
    // Disallowing a pair the robot itself ignores (adjacent links, SRDF) turns it back on.
    if (la >= 0 && lb >= 0 && robotIgnores(la, lb))
      changed = disallowed_.insert(key).second || changed;
  }
  if (changed) rebuildChecked();
}

bool BodyTable::robotIgnores(int link_a, int link_b) const {
  // RobotModel::collisionAllowed is false for the pairs it disables (SRDF, adjacent links,
  // a link with itself): those are never checked.
  return !robot_->collisionAllowed(link_a, link_b);
}

void BodyTable::rebuildChecked() {
  const std::size_t n = bodies_.size();
  checked_.assign(n * n, 0);
  auto mark = [&](std::size_t i, std::size_t j, bool check) {
    checked_[i * n + j] = checked_[j * n + i] = check ? 1 : 0;
  };
  // Every pair is checked but two links the robot ignores (adjacent, SRDF) and a held
  // object with its link; then the few pairs set by name override that. (Looking every
  // pair up by name instead, two strings built per pair, took 5-10% of a TAMP run.)
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Body& a = bodies_[i];
      const Body& c = bodies_[j];
      const bool held = (a.attached_link >= 0 && a.attached_link == c.link) ||
                        (c.attached_link >= 0 && c.attached_link == a.link);
      mark(i, j, !held && !(a.isLink() && c.isLink() && robotIgnores(a.link, c.link)));
    }
  }
  std::unordered_map<std::string, std::size_t> id;
  for (std::size_t i = 0; i < n; ++i) id.emplace(bodies_[i].name, i);
  auto ids = [&](const std::pair<std::string, std::string>& key) {
    const auto a = id.find(key.first);
    const auto b = id.find(key.second);
    return a == id.end() || b == id.end() || a->second == b->second
               ? std::optional<std::pair<std::size_t, std::size_t>>()
               : std::make_pair(a->second, b->second);
  };
  for (const auto& key : disallowed_) {  // back on: pairs the robot itself ignores
    const auto pair = ids(key);
    if (pair && bodies_[pair->first].isLink() && bodies_[pair->second].isLink() &&
        robotIgnores(bodies_[pair->first].link, bodies_[pair->second].link))
      mark(pair->first, pair->second, true);
  }
  for (const auto& key : allowed_) {
    if (const auto pair = ids(key)) mark(pair->first, pair->second, false);
  }
  ++revision_;
}

}  // namespace refinery::detail
