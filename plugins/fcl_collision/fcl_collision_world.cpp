#include "fcl_collision_world.h"

#include <algorithm>
#include <limits>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "convex_hull_cache.h"
#include "refinery/error.h"
#include "refinery/robot_state.h"
#include "tree_self_collide.h"

namespace refinery::detail {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> makeConvex(const ConvexHull& hull) {
  auto vertices =
      std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices.begin(), hull.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& face : hull.faces) {
    faces->push_back(static_cast<int>(face.size()));
    faces->insert(faces->end(), face.begin(), face.end());
  }
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.faces.size()), faces);
}

std::shared_ptr<fcl::CollisionGeometryd> makeBvh(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t.x()), static_cast<std::size_t>(t.y()),
                           static_cast<std::size_t>(t.z()));
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  model->addSubModel(vertices, triangles);
  model->endModel();
  return model;
}

std::shared_ptr<fcl::CollisionGeometryd> makePart(const Shape& shape, double padding,
                                                  const CollisionSettings& settings) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  const Shape s = paddedPrimitive(shape, padding);
  switch (shape.type) {
    case Shape::Type::Box:
      g = std::make_shared<fcl::Boxd>(s.box_size.x(), s.box_size.y(), s.box_size.z());
      break;
    case Shape::Type::Sphere: g = std::make_shared<fcl::Sphered>(s.radius); break;
    case Shape::Type::Cylinder: g = std::make_shared<fcl::Cylinderd>(s.radius, s.length); break;
    case Shape::Type::Mesh:
      g = settings.mesh_as == MeshMode::Mesh
              ? makeBvh(*shape.mesh)
              : makeConvex(
                    *cachedConvexHull(*shape.mesh, padding, 0.0, settings.hull_max_vertices));
      break;
  }
  g->computeLocalAABB();
  return g;
}

std::shared_ptr<const FclCollisionWorld::Geometry> makeGeometry(
    const std::vector<PlacedShape>& shapes, double padding, const CollisionSettings& settings) {
  if (shapes.empty()) return nullptr;
  auto g = std::make_shared<FclCollisionWorld::Geometry>();
  for (const PlacedShape& placed : shapes)
    g->push_back(FclCollisionWorld::Part{makePart(placed.shape, padding, settings), placed.origin});
  return g;
}

}  // namespace

void FclCollisionWorld::TightObject::setPose(const Pose& world_T_shape) {
  setTransform(world_T_shape);
  const fcl::AABBd& local = collisionGeometry()->aabb_local;
  const Eigen::Vector3d centre = world_T_shape * (0.5 * (local.min_ + local.max_));
  const Eigen::Vector3d half =
      world_T_shape.linear().cwiseAbs() * (0.5 * (local.max_ - local.min_));
  aabb.min_ = centre - half;
  aabb.max_ = centre + half;
}

void FclCollisionWorld::TightObject::refitLeaf() {
  // What HierarchyTree::refit() computes for this leaf's path, node->bv = children[0]->bv +
  // children[1]->bv (component-wise min and max, so exact), without visiting the nodes
  // whose leaves did not move.
  leaf->bv = aabb;
  for (auto* node = leaf->parent; node != nullptr; node = node->parent) {
    const fcl::AABBd& a = node->children[0]->bv;
    const fcl::AABBd& b = node->children[1]->bv;
    node->bv.min_ = a.min_.cwiseMin(b.min_);
    node->bv.max_ = a.max_.cwiseMax(b.max_);
  }
}

FclCollisionWorld::FclCollisionWorld(std::shared_ptr<const RobotModel> robot,
                                     const CollisionSettings& settings)
    : BodyTableWorld(BodyTable(std::move(robot)), settings) {
  // update() refits the tree; its default then re-inserts 10 leaves per call to keep it
  // balanced, which costs more than the whole query for a teleporting robot. The refitted
  // tree stays correct, and FCL still rebuilds it top-down if it gets much too deep.
  manager_.tree_incremental_balance_pass = 0;
  request_.num_max_contacts = 4;
  request_.enable_contact = true;  // the depth decides against penetration_tolerance
  for (std::size_t i = 0; i < table_.size(); ++i) {
    const Body& b = table_.body(i);
    objects_.push_back(
        makeObjects(i, makeGeometry(b.shapes, b.isPadded() ? settings_.padding : 0.0, settings_)));
  }
}

FclCollisionWorld::~FclCollisionWorld() = default;

FclCollisionWorld::BodyObjects FclCollisionWorld::makeObjects(
    std::size_t id, std::shared_ptr<const Geometry> geometry) {
  BodyObjects out;
  out.geometry = std::move(geometry);
  if (!out.geometry) return out;
  for (const Part& part : *out.geometry) {
    auto s = std::make_unique<ShapeObject>();
    s->object = std::make_unique<TightObject>(part.geometry);
    s->origin = part.origin;
    s->body = id;
    s->object->setUserData(s.get());
    s->object->shape = s.get();
    s->object->setPose(table_.body(id).pose * part.origin);
    manager_.registerObject(s->object.get());
    registrations_changed_ = true;
    out.shapes.push_back(std::move(s));
  }
  manager_dirty_ = true;
  return out;
}

void FclCollisionWorld::updatePadding(std::size_t id) {
  if (settings_.padding <= 0.0) return;
  const Body& b = table_.body(id);
  BodyObjects& o = objects_[id];
  std::shared_ptr<const Geometry>& wanted = b.isPadded() ? o.padded : o.unpadded;
  if (!wanted) wanted = makeGeometry(b.shapes, b.isPadded() ? settings_.padding : 0.0, settings_);
  if (wanted == o.geometry) return;
  // FCL objects cannot change their geometry: the body's objects are made anew.
  for (auto& s : o.shapes) manager_.unregisterObject(s->object.get());
  registrations_changed_ = true;
  BodyObjects fresh = makeObjects(id, wanted);
  fresh.unpadded = std::move(o.unpadded);
  fresh.padded = std::move(o.padded);
  o = std::move(fresh);
}

void FclCollisionWorld::syncPose(std::size_t id) {
  const Pose& pose = table_.body(id).pose;
  for (auto& s : objects_[id].shapes) {
    s->object->setPose(pose * s->origin);
    manager_dirty_ = true;
  }
}

void FclCollisionWorld::addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                                  const Pose& pose) {
  validateShapes(name, shapes);
  auto geometry = makeGeometry(shapes, 0.0, settings_);  // may throw: table unchanged
  const std::size_t id = table_.addObject(name, shapes, pose);
  objects_.push_back(makeObjects(id, geometry));
  objects_.back().unpadded = std::move(geometry);
}

void FclCollisionWorld::removeObject(const std::string& name) {
  const std::size_t id = table_.removeObject(name);
  for (auto& s : objects_[id].shapes) manager_.unregisterObject(s->object.get());
  registrations_changed_ = true;
  objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(id));
  for (std::size_t i = id; i < objects_.size(); ++i)
    for (auto& s : objects_[i].shapes) s->body = i;
  manager_dirty_ = true;
}

bool FclCollisionWorld::onPair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2) {
  // Every object in the manager is a TightObject.
  const ShapeObject* shape_a = static_cast<const TightObject*>(o1)->shape;
  const ShapeObject* shape_b = static_cast<const TightObject*>(o2)->shape;
  const std::size_t a = shape_a->body;
  const std::size_t b = shape_b->body;
  if (a == b || !table_.checked(a, b)) return false;
  const std::size_t slot_a = shape_a->slot;
  const std::size_t slot_b = shape_b->slot;
  if (free_pairs_.knownFree(slot_a, slot_b, table_.changedAt(a), table_.changedAt(b))) return false;
  const std::pair<std::size_t, std::size_t> key(std::min(a, b), std::max(a, b));
  if (report_ != nullptr && std::find(reported_.begin(), reported_.end(), key) != reported_.end())
    return false;  // this pair of bodies is already in the report (another shape pair)
  const auto free = [&] {
    free_pairs_.markFree(slot_a, slot_b, table_.now());
    return false;
  };
  result_.clear();
  fcl::collide(o1, o2, request_, result_);
  if (!result_.isCollision()) return free();
  double deepest = -1.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < result_.numContacts(); ++i) {
    const auto& c = result_.getContact(i);
    if (c.penetration_depth > deepest) {
      deepest = c.penetration_depth;
      point = c.pos;
    }
  }
  if (deepest <= settings_.penetration_tolerance) return free();
  if (settings_.padding > 0.0 && table_.body(a).isPadded() && table_.body(b).isPadded() &&
      !selfClearanceViolated(a, b, &deepest))
    return free();  // two robot parts: their padding guards against the world, not each other
  found_ = true;
  if (report_ == nullptr) return true;  // the verdict is known: stop the broadphase
  reported_.push_back(key);
  auto names = BodyTable::orderedPair(table_.body(a).name, table_.body(b).name);
  Contact contact;
  contact.body_a = std::move(names.first);
  contact.body_b = std::move(names.second);
  contact.depth = deepest;
  contact.point = point;
  report_->contacts.push_back(std::move(contact));
  return false;
}

void FclCollisionWorld::updateTree() {
  if (registrations_changed_) {
    // FCL's own update: it refits every leaf and, if the tree grown by insertions is too
    // deep, rebuilds it top-down. Only then does the tree change shape (refits keep it, and
    // incremental balancing is off), so the leaves are found once here.
    manager_.update();
    std::vector<const FclTreeNode*> stack;
    if (manager_.size() > 0) stack.push_back(manager_.getTree().getRoot());
    while (!stack.empty()) {
      auto* node = const_cast<FclTreeNode*>(stack.back());
      stack.pop_back();
      if (node->isLeaf()) {
        static_cast<TightObject*>(static_cast<fcl::CollisionObjectd*>(node->data))->leaf = node;
      } else {
        stack.push_back(node->children[0]);
        stack.push_back(node->children[1]);
      }
    }
    registrations_changed_ = false;
  } else {
    // update() would also set every unmoved leaf's box to the box it has and refit the
    // whole tree (an unordered_map walk and a recursion through libfcl per query); the
    // boxes come out the same when only the moved leaves' paths are refitted.
    for (std::size_t i = 0; i < objects_.size(); ++i)
      if (table_.changedAt(i) > boxes_at_)
        for (auto& shape : objects_[i].shapes) shape->object->refitLeaf();
  }
  boxes_at_ = table_.now();
  manager_dirty_ = false;
}

bool FclCollisionWorld::inCollision(CollisionReport* report) {
  if (slots_revision_ != table_.checkedRevision()) {
    // Bodies added, removed or attached, or pairs allowed: number the shapes afresh and
    // forget the free pairs (the cache is per shape: one free shape pair of two bodies
    // says nothing of their other shapes).
    std::size_t slot = 0;
    for (auto& body : objects_)
      for (auto& shape : body.shapes) shape->slot = slot++;
    free_pairs_.reset(slot);
    slots_revision_ = table_.checkedRevision();
  }
  if (manager_dirty_) updateTree();
  report_ = report;
  found_ = false;
  reported_.clear();
  if (report_ != nullptr) report_->clear();
  // manager_.collide(this, callback), with FCL's recursion compiled here (tree_self_collide.h).
  auto visit = [this](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2) {
    return onPair(o1, o2);
  };
  if (manager_.size() > 0) treeSelfCollide(manager_.getTree().getRoot(), visit);
  if (report_ != nullptr) sortContacts(*report_);
  report_ = nullptr;
  return found_;
}

namespace {

// The signed distance between two bodies' parts (negative: the deepest penetration).
double signedDistance(const FclCollisionWorld::Geometry& ga, const Pose& pa,
                      const FclCollisionWorld::Geometry& gb, const Pose& pb) {
  double best = std::numeric_limits<double>::infinity();
  const fcl::DistanceRequestd request(false, true);
  const fcl::CollisionRequestd penetration(1, true);
  for (const auto& part_a : ga) {
    for (const auto& part_b : gb) {
      const Pose ta = pa * part_a.origin;
      const Pose tb = pb * part_b.origin;
      fcl::DistanceResultd result;
      fcl::distance(part_a.geometry.get(), ta, part_b.geometry.get(), tb, request, result);
      double d = result.min_distance;
      if (d <= 0.0) {
        // Touching or penetrating: FCL's signed distance is not available for every pair,
        // the contact's penetration depth is.
        fcl::CollisionResultd contact;
        fcl::collide(part_a.geometry.get(), ta, part_b.geometry.get(), tb, penetration, contact);
        d = contact.numContacts() > 0 ? -contact.getContact(0).penetration_depth : 0.0;
      }
      best = std::min(best, d);
    }
  }
  return best;
}

}  // namespace

double FclCollisionWorld::distance(const std::string& body_a, const std::string& body_b) {
  const std::size_t a = table_.require(body_a, "distance");
  const std::size_t b = table_.require(body_b, "distance");
  if (a == b || !objects_[a].geometry || !objects_[b].geometry)
    return std::numeric_limits<double>::infinity();
  return signedDistance(*objects_[a].geometry, table_.body(a).pose, *objects_[b].geometry,
                        table_.body(b).pose);
}

const FclCollisionWorld::Geometry& FclCollisionWorld::selfGeometry(std::size_t id, bool clearance) {
  std::shared_ptr<const Geometry>& g = clearance ? objects_[id].self_padded : objects_[id].bare;
  if (!g)
    g = makeGeometry(table_.body(id).shapes, clearance ? 0.5 * settings_.self_padding : 0.0,
                     settings_);
  return *g;
}

bool FclCollisionWorld::selfClearanceViolated(std::size_t a, std::size_t b, double* depth) {
  const bool clearance = self_scope_.applies(table_.body(a), table_.body(b));
  const Geometry& ga = selfGeometry(a, clearance);
  const Geometry& gb = selfGeometry(b, clearance);
  *depth = 0.0;
  for (const Part& part_a : ga) {
    for (const Part& part_b : gb) {
      result_.clear();
      fcl::collide(part_a.geometry.get(), table_.body(a).pose * part_a.origin,
                   part_b.geometry.get(), table_.body(b).pose * part_b.origin, request_, result_);
      for (std::size_t i = 0; i < result_.numContacts(); ++i)
        *depth = std::max(*depth, result_.getContact(i).penetration_depth);
    }
  }
  return *depth > settings_.penetration_tolerance;
}

std::unique_ptr<CollisionWorld> FclCollisionWorld::clone() const {
  auto copy = std::unique_ptr<FclCollisionWorld>(new FclCollisionWorld(nullptr, settings_));
  copy->table_ = table_;
  copy->self_scope_ = self_scope_;
  copy->objects_.clear();
  for (std::size_t i = 0; i < table_.size(); ++i) {
    copy->objects_.push_back(copy->makeObjects(i, objects_[i].geometry));
    copy->objects_.back().unpadded = objects_[i].unpadded;
    copy->objects_.back().padded = objects_[i].padded;
    copy->objects_.back().self_padded = objects_[i].self_padded;
    copy->objects_.back().bare = objects_[i].bare;
  }
  return copy;
}

}  // namespace refinery::detail
