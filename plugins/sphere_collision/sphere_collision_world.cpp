#include "sphere_collision_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "refinery/error.h"
#include "refinery/robot_model.h"

namespace refinery::detail {

namespace {

/// Float rounding of the sphere tests, well under any tolerance that matters: a distance is
/// called "near" this much sooner, so that the cover stays on the safe side of FCL.
constexpr float kFloatSlack = 2e-6f;

void bound(const std::vector<CoverSphere>& cover, Eigen::Vector3d& center, double& radius) {
  center.setZero();
  for (const auto& s : cover) center += s.center;
  if (!cover.empty()) center /= static_cast<double>(cover.size());
  radius = 0.0;
  for (const auto& s : cover) radius = std::max(radius, (s.center - center).norm() + s.radius);
}

/// The spheres of `s` whose surface comes within `reach` of the sphere (center, radius),
/// into `out` (reused: no allocation once it is large enough); `s` itself for an infinite
/// reach.
const SphereArrays& nearBound(const SphereArrays& s, const Eigen::Vector3d& center, double radius,
                              float reach, SphereArrays& out) {
  if (!std::isfinite(reach)) return s;
  std::size_t n = 0;
  if (out.x.size() < s.padded()) {  // room for every sphere of s and its batch's padding
    out.x.resize(s.padded());
    out.y.resize(s.padded());
    out.z.resize(s.padded());
    out.r.resize(s.padded());
  }
  for (std::size_t i = 0; i < s.count; ++i) {
    const double d = (Eigen::Vector3d(s.x[i], s.y[i], s.z[i]) - center).norm() - s.r[i] - radius;
    if (d >= reach) continue;
    out.x[n] = s.x[i];
    out.y[n] = s.y[i];
    out.z[n] = s.z[i];
    out.r[n] = s.r[i];
    ++n;
  }
  out.count = n;
  // The rest of the last batch: far away.
  const std::size_t padded = (n + kLanes - 1) / kLanes * kLanes;
  for (std::size_t i = n; i < padded; ++i) {
    out.x[i] = out.y[i] = out.z[i] = 1e18f;
    out.r[i] = 0.0f;
  }
  return out;
}

}  // namespace

SphereCollisionWorld::SphereCollisionWorld(std::shared_ptr<const RobotModel> robot,
                                           const CollisionSettings& settings, double max_radius)
    : BodyTableWorld(BodyTable(std::move(robot)), settings),
      max_radius_(max_radius),
      geometry_(table_.size()),
      objects_(std::make_unique<FclCollisionWorld>(nullptr, settings)) {
  for (std::size_t id = 0; id < table_.size(); ++id) {
    makeCover(id);
    syncPose(id);
  }
}

SphereCollisionWorld::SphereCollisionWorld(const SphereCollisionWorld& other)
    : BodyTableWorld(other.table_, other.settings_),
      max_radius_(other.max_radius_),
      geometry_(other.geometry_),
      objects_(static_cast<FclCollisionWorld*>(other.objects_->clone().release())) {}

std::unique_ptr<CollisionWorld> SphereCollisionWorld::clone() const {
  return std::unique_ptr<CollisionWorld>(new SphereCollisionWorld(*this));
}

bool SphereCollisionWorld::robotSide(std::size_t id) const {
  const Body& body = table_.body(id);
  return body.isLink() || body.attached_link >= 0;
}

void SphereCollisionWorld::makeCover(std::size_t id) {
  const Body& body = table_.body(id);
  BodyGeometry& g = geometry_[id];
  g.cover.reset();
  g.primitives.clear();
  g.primitive_bounds.clear();
  if (robotSide(id)) {
    const double padding = body.isPadded() ? settings_.padding : 0.0;
    g.cover = std::make_shared<const std::vector<CoverSphere>>(
        coverShapes(body.shapes, max_radius_, padding));
    bound(*g.cover, g.bound_local, g.bound_radius);
    g.spheres.resize(g.cover->size());
    return;
  }
  // A free object: its exact primitives (a mesh as the box around its hull).
  for (const PlacedShape& placed : body.shapes) {
    Primitive p;
    const Shape& s = placed.shape;
    Pose local = placed.origin;
    switch (s.type) {
      case Shape::Type::Box:
        p.kind = Primitive::Kind::Box;
        for (int k = 0; k < 3; ++k) p.half[k] = static_cast<float>(0.5 * s.box_size[k]);
        break;
      case Shape::Type::Sphere:
        p.kind = Primitive::Kind::Sphere;
        p.half[0] = static_cast<float>(s.radius);
        break;
      case Shape::Type::Cylinder:
        p.kind = Primitive::Kind::Cylinder;
        p.half[0] = static_cast<float>(s.radius);
        p.half[2] = static_cast<float>(0.5 * s.length);
        break;
      case Shape::Type::Mesh: {
        const auto [lo, hi] = hullBox(*s.mesh);
        p.kind = Primitive::Kind::Box;
        for (int k = 0; k < 3; ++k) p.half[k] = static_cast<float>(0.5 * (hi[k] - lo[k]));
        local = local * Eigen::Translation3d(0.5 * (lo + hi));
        break;
      }
    }
    g.primitives.push_back(p);
    const double reach = p.kind == Primitive::Kind::Sphere
                             ? p.half[0]
                             : Eigen::Vector3d(p.half[0], p.half[1], p.half[2]).norm();
    // The bound's centre is kept in the body frame here and moved to the world in syncPose.
    g.primitive_bounds.emplace_back(local.translation(), reach);
    g.primitive_locals.push_back(local);
  }
}

void SphereCollisionWorld::syncPose(std::size_t id) {
  const Body& body = table_.body(id);
  BodyGeometry& g = geometry_[id];
  if (g.cover) {
    // Only the bound moves now; the spheres follow when a query needs them (most parts are
    // far from most things, and their bound says so).
    g.bound_world = body.pose * g.bound_local;
    g.spheres_stale = true;
    return;
  }
  for (std::size_t k = 0; k < g.primitives.size(); ++k) {
    const Pose world = body.pose * g.primitive_locals[k];
    g.primitives[k].setPose(world);
    g.primitive_bounds[k].first = world.translation();
  }
  ++objects_revision_;
  if (objects_->hasObject(body.name)) objects_->setObjectPose(body.name, body.pose);
}

void SphereCollisionWorld::updatePadding(std::size_t id) {
  ++objects_revision_;
  const Body& body = table_.body(id);
  if (body.attached_link >= 0) {
    if (objects_->hasObject(body.name)) objects_->removeObject(body.name);
  } else {
    objects_->addObject(body.name, body.shapes, body.pose);
  }
  makeCover(id);
}

void SphereCollisionWorld::allowedChanged(const std::string& body_a, const std::string& body_b,
                                          bool allowed) {
  ++objects_revision_;
  // The object world keeps the pair by name too, for whenever both objects are in it.
  objects_->setCollisionAllowed(body_a, body_b, allowed);
}

void SphereCollisionWorld::addObject(const std::string& name,
                                     const std::vector<PlacedShape>& shapes, const Pose& pose) {
  const std::size_t id = table_.addObject(name, shapes, pose);
  geometry_.insert(geometry_.begin() + static_cast<std::ptrdiff_t>(id), BodyGeometry{});
  makeCover(id);
  syncPose(id);
  objects_->addObject(name, shapes, pose);
}

void SphereCollisionWorld::removeObject(const std::string& name) {
  ++objects_revision_;
  const std::size_t id = table_.removeObject(name);
  geometry_.erase(geometry_.begin() + static_cast<std::ptrdiff_t>(id));
  if (objects_->hasObject(name)) objects_->removeObject(name);
}

float SphereCollisionWorld::objectThreshold() const {
  return -static_cast<float>(settings_.penetration_tolerance) + kFloatSlack;
}

float SphereCollisionWorld::robotThreshold() const {
  // Both covers of two robot parts are grown by `padding`; the parts keep self_padding apart.
  return static_cast<float>(settings_.self_padding - 2.0 * settings_.padding) + objectThreshold();
}

float SphereCollisionWorld::threshold(std::size_t a, std::size_t b) const {
  return robotSide(a) && robotSide(b) ? robotThreshold() : objectThreshold();
}

const SphereArrays& SphereCollisionWorld::spheresOf(std::size_t id) {
  BodyGeometry& g = geometry_[id];
  if (!g.spheres_stale) return g.spheres;
  const Pose& pose = table_.body(id).pose;
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d t = pose.translation();
  for (std::size_t i = 0; i < g.cover->size(); ++i) {
    const CoverSphere& s = (*g.cover)[i];
    const Eigen::Vector3d c = r * s.center + t;
    g.spheres.x[i] = static_cast<float>(c.x());
    g.spheres.y[i] = static_cast<float>(c.y());
    g.spheres.z[i] = static_cast<float>(c.z());
    g.spheres.r[i] = static_cast<float>(s.radius);
  }
  g.spheres_stale = false;
  return g.spheres;
}

float SphereCollisionWorld::pairDistance(std::size_t robot_side, std::size_t other, float reach,
                                         bool first_hit, std::size_t* nearest) {
  spheresOf(robot_side);
  if (geometry_[other].cover) spheresOf(other);
  const BodyGeometry& a = geometry_[robot_side];
  const BodyGeometry& b = geometry_[other];
  if (b.cover) {
    // Only the spheres of each that come within `reach` of the other's bounding sphere can
    // be nearer than `reach` to any sphere of the other.
    const SphereArrays& near_a =
        nearBound(a.spheres, b.bound_world, b.bound_radius, reach, scratch_a_);
    const SphereArrays& near_b =
        nearBound(b.spheres, a.bound_world, a.bound_radius, reach, scratch_b_);
    if (near_a.count == 0 || near_b.count == 0) return reach;
    if (first_hit) return anyNearer(near_a, near_b, reach) ? reach - 1.0f : reach;
    return leastDistance(near_a, near_b, nullptr);
  }
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < b.primitives.size(); ++k) {
    const auto& [center, extent] = b.primitive_bounds[k];
    if (boundGap(center, extent, a.bound_world, a.bound_radius) >= reach) continue;
    if (first_hit) {
      if (anyNearer(a.spheres, b.primitives[k], reach)) return reach - 1.0f;
      continue;
    }
    std::size_t at = 0;
    const float d = leastDistance(a.spheres, b.primitives[k], &at);
    if (d < best) {
      best = d;
      if (nearest) *nearest = at;
    }
  }
  return first_hit ? reach : std::min(best, reach);
}

bool SphereCollisionWorld::objectsCollide() {
  if (objects_checked_at_ != objects_revision_) {
    objects_collide_ = objects_->inCollision(nullptr);
    objects_checked_at_ = objects_revision_;
  }
  return objects_collide_;
}

bool SphereCollisionWorld::inCollision(CollisionReport* report) {
  if (!report) return objectsCollide() || robotCollides();
  report->contacts.clear();
  CollisionReport between_objects;
  objects_collide_ = objects_->inCollision(&between_objects);
  objects_checked_at_ = objects_revision_;
  report->contacts = std::move(between_objects.contacts);
  bool found = objects_collide_;
  const std::size_t n = table_.size();
  for (std::size_t a = 0; a < n; ++a) {
    const bool a_robot = robotSide(a);
    for (std::size_t b = a + 1; b < n; ++b) {
      if (!a_robot && !robotSide(b)) continue;
      if (!table_.checked(a, b)) continue;
      const std::size_t r = a_robot ? a : b;  // a robot-side body first
      const std::size_t o = a_robot ? b : a;
      const float limit = threshold(r, o);
      const BodyGeometry& gr = geometry_[r];
      const BodyGeometry& go = geometry_[o];
      if (go.cover &&
          boundGap(gr.bound_world, gr.bound_radius, go.bound_world, go.bound_radius) >= limit)
        continue;
      std::size_t nearest = std::numeric_limits<std::size_t>::max();
      const float d = pairDistance(r, o, limit, /*first_hit=*/false, &nearest);
      if (d >= limit) continue;
      found = true;
      const auto names = BodyTable::orderedPair(table_.body(a).name, table_.body(b).name);
      Contact contact{names.first, names.second, std::max(0.0, -static_cast<double>(d)),
                      Eigen::Vector3d::Zero()};
      if (nearest < gr.spheres.count)
        contact.point =
            Eigen::Vector3d(gr.spheres.x[nearest], gr.spheres.y[nearest], gr.spheres.z[nearest]);
      report->contacts.push_back(contact);
    }
  }
  sortContacts(*report);
  return found;
}

void SphereCollisionWorld::refreshLayout() {
  const auto revision = std::make_pair(table_.checkedRevision(), objects_revision_);
  if (revision == layout_revision_ && robot_ids_.size() + object_ids_.size() == table_.size())
    return;
  layout_revision_ = revision;
  robot_ids_.clear();
  object_ids_.clear();
  for (std::size_t id = 0; id < table_.size(); ++id)
    (robotSide(id) ? robot_ids_ : object_ids_).push_back(id);
  part_bounds_.resize(robot_ids_.size());
  bound_distances_.assign(part_bounds_.padded(), 0.0f);
  every_part_checked_.assign(object_ids_.size(), true);
  for (std::size_t k = 0; k < object_ids_.size(); ++k)
    for (std::size_t r : robot_ids_)
      if (!table_.checked(r, object_ids_[k])) every_part_checked_[k] = false;
}

bool SphereCollisionWorld::pairCollides(std::size_t robot_side, std::size_t other) {
  if (!table_.checked(robot_side, other)) return false;
  const float limit = threshold(robot_side, other);
  const BodyGeometry& a = geometry_[robot_side];
  const BodyGeometry& b = geometry_[other];
  if (b.cover && boundGap(a.bound_world, a.bound_radius, b.bound_world, b.bound_radius) >= limit)
    return false;
  return pairDistance(robot_side, other, limit, /*first_hit=*/true, nullptr) < limit;
}

bool SphereCollisionWorld::robotCollides() {
  refreshLayout();
  // The bounding sphere of every robot part in one array: each primitive of an object that
  // every part is checked against meets all of them in one SIMD pass, and only the parts
  // whose bound comes near it have their spheres checked.
  for (std::size_t i = 0; i < robot_ids_.size(); ++i) {
    const BodyGeometry& g = geometry_[robot_ids_[i]];
    part_bounds_.x[i] = static_cast<float>(g.bound_world.x());
    part_bounds_.y[i] = static_cast<float>(g.bound_world.y());
    part_bounds_.z[i] = static_cast<float>(g.bound_world.z());
    part_bounds_.r[i] = static_cast<float>(g.bound_radius);
  }
  const float to_objects = objectThreshold();
  for (std::size_t k = 0; k < object_ids_.size(); ++k) {
    const std::size_t o = object_ids_[k];
    if (every_part_checked_[k]) {
      for (const Primitive& p : geometry_[o].primitives) {
        distancesTo(part_bounds_, p, bound_distances_.data());
        for (std::size_t i = 0; i < robot_ids_.size(); ++i) {
          if (bound_distances_[i] < to_objects &&
              anyNearer(spheresOf(robot_ids_[i]), p, to_objects))
            return true;
        }
      }
      continue;
    }
    for (std::size_t r : robot_ids_)
      if (pairCollides(r, o)) return true;
  }
  // The robot's parts against each other.
  for (std::size_t i = 0; i < robot_ids_.size(); ++i)
    for (std::size_t j = i + 1; j < robot_ids_.size(); ++j)
      if (pairCollides(robot_ids_[i], robot_ids_[j])) return true;
  return false;
}

double SphereCollisionWorld::distance(const std::string& body_a, const std::string& body_b) {
  const std::size_t a = table_.require(body_a, "distance");
  const std::size_t b = table_.require(body_b, "distance");
  if (!robotSide(a) && !robotSide(b)) return objects_->distance(body_a, body_b);
  const bool a_robot = robotSide(a);
  return pairDistance(a_robot ? a : b, a_robot ? b : a, std::numeric_limits<float>::infinity(),
                      /*first_hit=*/false, nullptr);
}

}  // namespace refinery::detail
