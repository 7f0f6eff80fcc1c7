#include "bullet_collision_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include "convex_hull_cache.h"
#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"

namespace refinery::detail {

namespace {

// Bullet rounds convex shapes by a margin. Boxes and cylinders keep their outer size
// (the margin is taken from inside), hulls are shrunk by it first: the geometry stays
// exact on the faces and is rounded by this much at edges only.
constexpr double kMargin = 1e-3;

btTransform toBt(const Pose& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d t = pose.translation();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(t.x(), t.y(), t.z()));
}

double marginFor(double smallest_half_extent) {
  return std::min(kMargin, 0.25 * smallest_half_extent);
}

}  // namespace

struct BulletCollisionWorld::Geometry {
  std::vector<std::unique_ptr<btCollisionShape>> owned;
  btCollisionShape* root = nullptr;
  /// Every convex child with its transform in the body frame (for distance()).
  std::vector<std::pair<const btConvexShape*, btTransform>> convex;
};

namespace {

std::unique_ptr<btConvexShape> makeConvex(const Shape& shape, double padding,
                                          int hull_max_vertices) {
  std::unique_ptr<btConvexShape> out;
  switch (shape.type) {
    case Shape::Type::Box: {
      const Shape s = paddedPrimitive(shape, padding);
      const Eigen::Vector3d h = 0.5 * s.box_size;
      out = std::make_unique<btBoxShape>(btVector3(h.x(), h.y(), h.z()));
      out->setMargin(marginFor(h.minCoeff()));
      break;
    }
    case Shape::Type::Sphere: {
      const Shape s = paddedPrimitive(shape, padding);
      out = std::make_unique<btSphereShape>(s.radius);
      break;
    }
    case Shape::Type::Cylinder: {
      const Shape s = paddedPrimitive(shape, padding);
      out = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
      out->setMargin(marginFor(std::min(s.radius, 0.5 * s.length)));
      break;
    }
    case Shape::Type::Mesh: {
      const auto hull = cachedConvexHull(*shape.mesh, padding, kMargin, hull_max_vertices);
      std::vector<btVector3> points;
      points.reserve(hull->vertices.size());
      for (const auto& v : hull->vertices) points.emplace_back(v.x(), v.y(), v.z());
      auto convex = std::make_unique<btConvexHullShape>(
          &points[0].x(), static_cast<int>(points.size()), static_cast<int>(sizeof(btVector3)));
      convex->setMargin(hull->shrink);
      out = std::move(convex);
      break;
    }
  }
  return out;
}

std::shared_ptr<const BulletCollisionWorld::Geometry> makeGeometry(
    const std::vector<PlacedShape>& shapes, double padding, int hull_max_vertices) {
  if (shapes.empty()) return nullptr;
  auto g = std::make_shared<BulletCollisionWorld::Geometry>();
  for (const PlacedShape& placed : shapes) {
    std::unique_ptr<btConvexShape> convex = makeConvex(placed.shape, padding, hull_max_vertices);
    g->convex.emplace_back(convex.get(), toBt(placed.origin));
    g->owned.push_back(std::move(convex));
  }
  if (shapes.size() == 1 && shapes[0].origin.isApprox(Pose::Identity(), 0.0)) {
    g->root = g->owned[0].get();
  } else {
    auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(shapes.size()));
    for (auto& [child, transform] : g->convex)
      compound->addChildShape(transform, const_cast<btConvexShape*>(child));
    g->root = compound.get();
    g->owned.push_back(std::move(compound));
  }
  return g;
}

}  // namespace

BulletCollisionWorld::BulletCollisionWorld(std::shared_ptr<const RobotModel> robot,
                                           const CollisionSettings& settings)
    : BodyTableWorld(BodyTable(std::move(robot)), settings) {
  createWorld();
  for (std::size_t i = 0; i < table_.size(); ++i) {
    const Body& b = table_.body(i);
    objects_.push_back(makeObject(i, makeGeometry(b.shapes, b.isPadded() ? settings_.padding : 0.0,
                                                  settings_.hull_max_vertices)));
  }
}

BulletCollisionWorld::BulletCollisionWorld(const BulletCollisionWorld& other, int)
    : BodyTableWorld(other.table_, other.settings_) {
  createWorld();
  for (std::size_t i = 0; i < table_.size(); ++i) {
    objects_.push_back(makeObject(i, other.objects_[i].geometry));
    objects_.back().unpadded = other.objects_[i].unpadded;
    objects_.back().padded = other.objects_[i].padded;
    objects_.back().self_padded = other.objects_[i].self_padded;
    objects_.back().bare = other.objects_[i].bare;
  }
}

BulletCollisionWorld::~BulletCollisionWorld() = default;

void BulletCollisionWorld::createWorld() {
  configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
  algorithms_ = std::make_unique<PairAlgorithms>(dispatcher_.get());
  // checked_revision_ stays 0 (the table's revision is >= 1): the first query boxes every
  // body and sizes the pair tables.
}

BulletCollisionWorld::BodyObject BulletCollisionWorld::makeObject(
    std::size_t id, std::shared_ptr<const Geometry> geometry) {
  BodyObject o;
  o.geometry = std::move(geometry);
  if (o.geometry) {
    o.object = std::make_unique<btCollisionObject>();
    o.object->setCollisionShape(o.geometry->root);
    o.object->setWorldTransform(toBt(table_.body(id).pose));
  }
  return o;
}

void BulletCollisionWorld::updateBox(std::size_t id) {
  // btCollisionWorld::updateSingleAabb pads every box by Bullet's global contact breaking
  // threshold, 2 cm, to collect near-contacts for simulation. Only penetrations count
  // here: the tight box keeps more pairs out of the narrowphase.
  const btCollisionObject* object = objects_[id].object.get();
  if (object == nullptr) return;  // no shapes: no box, no pairs
  btVector3 lo, hi;
  object->getCollisionShape()->getAabb(object->getWorldTransform(), lo, hi);
  broadphase_.setBox(id, lo, hi);
}

void BulletCollisionWorld::updatePadding(std::size_t id) {
  if (settings_.padding <= 0.0) return;
  const Body& b = table_.body(id);
  BodyObject& o = objects_[id];
  std::shared_ptr<const Geometry>& wanted = b.isPadded() ? o.padded : o.unpadded;
  if (!wanted)
    wanted =
        makeGeometry(b.shapes, b.isPadded() ? settings_.padding : 0.0, settings_.hull_max_vertices);
  if (wanted == o.geometry) return;
  // A new object rather than setCollisionShape, and the algorithms made for the old shape
  // (their manifolds name the old object) go with it.
  algorithms_->clearBody(id);
  BodyObject fresh = makeObject(id, wanted);
  fresh.unpadded = std::move(o.unpadded);
  fresh.padded = std::move(o.padded);
  o = std::move(fresh);
}

void BulletCollisionWorld::syncPose(std::size_t id) {
  if (objects_[id].object) objects_[id].object->setWorldTransform(toBt(table_.body(id).pose));
}

void BulletCollisionWorld::addObject(const std::string& name,
                                     const std::vector<PlacedShape>& shapes, const Pose& pose) {
  validateShapes(name, shapes);
  auto geometry = makeGeometry(shapes, 0.0,
                               settings_.hull_max_vertices);  // before the table changes: may throw
  const std::size_t id = table_.addObject(name, shapes, pose);
  objects_.push_back(makeObject(id, geometry));
  objects_.back().unpadded = std::move(geometry);
}

void BulletCollisionWorld::removeObject(const std::string& name) {
  const std::size_t id = table_.removeObject(name);
  algorithms_->clear(0);  // the ids of later bodies change; the next query makes them anew
  objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(id));
}

void BulletCollisionWorld::processPair(std::size_t a, std::size_t b) {
  btCollisionObject* o0 = objects_[a].object.get();
  btCollisionObject* o1 = objects_[b].object.get();
  if (!dispatcher_->needsCollision(o0, o1)) return;
  if (free_pairs_.knownFree(a, b, table_.changedAt(a), table_.changedAt(b))) return;

  // Body a first, as btHashedOverlappingPairCache ordered a pair by proxy creation, which
  // was the body order: a pair's contacts are computed the same way round as before.
  btCollisionObjectWrapper w0(nullptr, o0->getCollisionShape(), o0, o0->getWorldTransform(), -1,
                              -1);
  btCollisionObjectWrapper w1(nullptr, o1->getCollisionShape(), o1, o1->getWorldTransform(), -1,
                              -1);
  btCollisionAlgorithm*& algorithm = algorithms_->at(a, b);
  if (!algorithm)
    algorithm = dispatcher_->findAlgorithm(&w0, &w1, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  if (!algorithm) return;
  // Manifolds are persistent in Bullet (made for simulation): points of an earlier query
  // would survive into this one. Each query here is independent, so start empty.
  manifolds_.resize(0);
  algorithm->getAllContactManifolds(manifolds_);
  for (int i = 0; i < manifolds_.size(); ++i) manifolds_[i]->clearManifold();
  btManifoldResult result(&w0, &w1);
  algorithm->processCollision(&w0, &w1, dispatch_info_, &result);

  manifolds_.resize(0);
  algorithm->getAllContactManifolds(manifolds_);
  double deepest = 0.0;
  btVector3 point(0, 0, 0);
  bool touching = deepestOfManifolds(&deepest, &point);
  if (touching && settings_.padding > 0.0 && table_.body(a).isPadded() &&
      table_.body(b).isPadded() && !selfClearanceViolated(a, b, &deepest))
    touching = false;  // two robot parts: their padding guards against the world, not each other
  if (!touching) {
    free_pairs_.markFree(a, b, table_.now());
    return;
  }
  found_ = true;
  if (report_ != nullptr) {
    auto names = BodyTable::orderedPair(table_.body(a).name, table_.body(b).name);
    Contact c;
    c.body_a = std::move(names.first);
    c.body_b = std::move(names.second);
    c.depth = deepest;
    c.point = Eigen::Vector3d(point.x(), point.y(), point.z());
    report_->contacts.push_back(std::move(c));
  }
}

bool BulletCollisionWorld::deepestOfManifolds(double* depth, btVector3* point) {
  bool touching = false;
  for (int i = 0; i < manifolds_.size(); ++i) {
    const btPersistentManifold* m = manifolds_[i];
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      const double d = -p.getDistance();
      if (d > settings_.penetration_tolerance && (!touching || d > *depth)) {
        touching = true;
        *depth = d;
        *point = p.getPositionWorldOnB();
      }
    }
  }
  return touching;
}

bool BulletCollisionWorld::inCollision(CollisionReport* report) {
  if (checked_revision_ != table_.checkedRevision()) {
    // Which pairs are checked changed (attach, allow, add, remove), and the ids may have
    // too: every body is boxed and its pairs found again, and the kept algorithms and
    // verdicts are dropped.
    broadphase_.reset(table_);
    algorithms_->clear(table_.size());
    free_pairs_.reset(table_.size());
    for (std::size_t i = 0; i < objects_.size(); ++i) updateBox(i);
    checked_revision_ = table_.checkedRevision();
  } else {
    // Only the bodies that changed since the last query get a new box.
    for (std::size_t i = 0; i < objects_.size(); ++i)
      if (table_.changedAt(i) > aabbs_at_) updateBox(i);
  }
  aabbs_at_ = table_.now();
  broadphase_.update([this](std::size_t a, std::size_t b) { algorithms_->clearPair(a, b); });
  report_ = report;
  found_ = false;
  if (report_ != nullptr) report_->clear();
  broadphase_.forEachPair([this](std::size_t a, std::size_t b) {
    processPair(a, b);
    return report_ != nullptr || !found_;  // without a report, the first contact decides
  });
  if (report_ != nullptr) sortContacts(*report_);
  report_ = nullptr;
  return found_;
}

namespace {

// The signed distance between two bodies' convex pieces (negative: penetration depth).
double signedDistance(const BulletCollisionWorld::Geometry& ga, const btTransform& ta,
                      const BulletCollisionWorld::Geometry& gb, const btTransform& tb) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [sa, la] : ga.convex) {
    for (const auto& [sb, lb] : gb.convex) {
      btGjkEpaSolver2::sResults r;
      const btTransform wa = ta * la;
      const btTransform wb = tb * lb;
      const btVector3 guess = wb.getOrigin() - wa.getOrigin();
      // GJK/EPA run on the shapes without their margins (a sphere is a point with a margin
      // of its radius); the margins are taken off afterwards.
      double d = 0.0;
      if (btGjkEpaSolver2::SignedDistance(sa, wa, sb, wb, guess, r))
        d = r.distance - sa->getMargin() - sb->getMargin();
      best = std::min(best, d);
    }
  }
  return best;
}

}  // namespace

double BulletCollisionWorld::distance(const std::string& body_a, const std::string& body_b) {
  const std::size_t a = table_.require(body_a, "distance");
  const std::size_t b = table_.require(body_b, "distance");
  if (a == b || !objects_[a].geometry || !objects_[b].geometry)
    return std::numeric_limits<double>::infinity();
  return signedDistance(*objects_[a].geometry, toBt(table_.body(a).pose), *objects_[b].geometry,
                        toBt(table_.body(b).pose));
}

const BulletCollisionWorld::Geometry& BulletCollisionWorld::selfGeometry(std::size_t id,
                                                                         bool clearance) {
  BodyObject& o = objects_[id];
  std::shared_ptr<const Geometry>& g = clearance ? o.self_padded : o.bare;
  if (!g)
    g = makeGeometry(table_.body(id).shapes, clearance ? 0.5 * settings_.self_padding : 0.0,
                     settings_.hull_max_vertices);
  return *g;
}

double BulletCollisionWorld::deepestContact(const Geometry& ga, const Pose& pa, const Geometry& gb,
                                            const Pose& pb) {
  // Two throw-away objects through the same contact algorithms as processPair, so that a
  // self pair is judged exactly as a world without padding judges it (GJK distances on
  // margin-rounded shapes differ from the box-box contacts by up to a millimetre).
  btCollisionObject oa;
  btCollisionObject ob;
  oa.setCollisionShape(ga.root);
  ob.setCollisionShape(gb.root);
  oa.setWorldTransform(toBt(pa));
  ob.setWorldTransform(toBt(pb));
  btCollisionObjectWrapper wa(nullptr, ga.root, &oa, oa.getWorldTransform(), -1, -1);
  btCollisionObjectWrapper wb(nullptr, gb.root, &ob, ob.getWorldTransform(), -1, -1);
  btCollisionAlgorithm* algorithm =
      dispatcher_->findAlgorithm(&wa, &wb, nullptr, BT_CONTACT_POINT_ALGORITHMS);
  if (algorithm == nullptr) return 0.0;
  btManifoldResult result(&wa, &wb);
  btDispatcherInfo info;
  algorithm->processCollision(&wa, &wb, info, &result);
  btManifoldArray manifolds;
  algorithm->getAllContactManifolds(manifolds);
  double deepest = 0.0;
  for (int i = 0; i < manifolds.size(); ++i)
    for (int k = 0; k < manifolds[i]->getNumContacts(); ++k)
      deepest = std::max(deepest, -manifolds[i]->getContactPoint(k).getDistance());
  algorithm->~btCollisionAlgorithm();
  dispatcher_->freeCollisionAlgorithm(algorithm);
  return deepest;
}

bool BulletCollisionWorld::selfClearanceViolated(std::size_t a, std::size_t b, double* depth) {
  const bool clearance = self_scope_.applies(table_.body(a), table_.body(b));
  *depth = deepestContact(selfGeometry(a, clearance), table_.body(a).pose,
                          selfGeometry(b, clearance), table_.body(b).pose);
  return *depth > settings_.penetration_tolerance;
}

std::unique_ptr<CollisionWorld> BulletCollisionWorld::clone() const {
  return std::unique_ptr<CollisionWorld>(new BulletCollisionWorld(*this, 0));
}

}  // namespace refinery::detail
