#pragma once
// BulletCollisionWorld: a CollisionWorld on Bullet's btCollisionWorld. One
// btCollisionObject per body (a btCompoundShape when a body has several shapes or an
// offset one), a btDbvtBroadphase, and a near callback that skips the pairs the BodyTable
// does not check before any narrowphase runs. Boxes, spheres and cylinders are native
// Bullet shapes; meshes are convex hulls (btConvexHullShape). A query re-boxes only the
// bodies that moved since the last one, and skips pairs that were free and have not moved
// since (FreePairCache).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "body_table.h"
#include "collision_settings.h"
#include "free_pair_cache.h"
#include "refinery/collision_world.h"

namespace refinery::detail {

class BulletCollisionWorld final : public CollisionWorld {
 public:
  BulletCollisionWorld(std::shared_ptr<const RobotModel> robot, const CollisionSettings& settings);
  ~BulletCollisionWorld() override;

  void setRobotState(const RobotState& state) override;
  void addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                 const Pose& pose) override;
  void removeObject(const std::string& name) override;
  bool hasObject(const std::string& name) const override;
  void setObjectPose(const std::string& name, const Pose& pose) override;
  Pose objectPose(const std::string& name) const override;
  void attachObject(const std::string& object, const std::string& link,
                    const Pose& link_T_object) override;
  void detachObject(const std::string& object) override;
  void setCollisionAllowed(const std::string& body_a, const std::string& body_b,
                           bool allowed) override;
  bool inCollision(CollisionReport* report = nullptr) override;
  double distance(const std::string& body_a, const std::string& body_b) override;
  std::unique_ptr<CollisionWorld> clone() const override;

  /// Immutable Bullet shapes of one body, shared between clones.
  struct Geometry;

 private:
  class Dispatcher;
  /// Keeps pairs that are never checked (adjacent links, SRDF pairs, allowed pairs) out of
  /// the broadphase's pair cache altogether.
  struct PairFilter : btOverlapFilterCallback {
    const BodyTable* table = nullptr;
    bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override;
  };
  struct BodyObject {
    std::shared_ptr<const Geometry> geometry;  ///< in use (padded or not, see Body::isPadded)
    /// Objects with padding > 0: each variant once built, so that attaching and detaching
    /// again only swaps (shared with clones).
    std::shared_ptr<const Geometry> unpadded, padded;
    std::shared_ptr<const Geometry> self_padded;  ///< robot parts: see selfGeometry
    std::unique_ptr<btCollisionObject> object;    // null for a body without shapes
  };

  BulletCollisionWorld(const BulletCollisionWorld& other, int /*clone tag*/);
  void createWorld();
  BodyObject makeObject(std::size_t id, std::shared_ptr<const Geometry> geometry);
  /// Swaps an object's geometry for the padded or unpadded one after attach/detach.
  void updatePadding(std::size_t id);
  void syncPose(std::size_t id);
  /// Gives the object's broadphase proxy its tight box (processPair relies on that).
  void updateBox(btCollisionObject& object);
  /// The body's shapes padded by self_padding / 2 (built once, then shared with clones).
  const Geometry& selfGeometry(std::size_t id);
  /// For two robot parts whose padded shapes touch: whether their self geometries
  /// collide (the bare shapes are closer than self_padding), and how deep.
  bool selfClearanceViolated(std::size_t a, std::size_t b, double* depth);
  /// The deepest contact between two geometries, by the narrowphase inCollision uses.
  double deepestContact(const Geometry& ga, const Pose& pa, const Geometry& gb, const Pose& pb);
  void reindexFrom(std::size_t id);
  static void nearCallback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                           const btDispatcherInfo& info);
  void processPair(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                   const btDispatcherInfo& info);

  BodyTable table_;
  CollisionSettings settings_;
  // Declaration order matters: the world is destroyed first, while the objects, the
  // broadphase and the dispatcher it refers to still exist.
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<Dispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::vector<BodyObject> objects_;  // parallel to table_.bodies()
  std::unique_ptr<btCollisionWorld> world_;
  PairFilter filter_;
  std::uint64_t filtered_revision_ = 0;  // table_.checkedRevision() the pair cache reflects
  FreePairCache free_pairs_;             // by body id
  std::uint64_t aabbs_at_ = 0;           // table_.now() when the boxes were last updated

  // Per-query state, kept to avoid allocations in the loop.
  CollisionReport* report_ = nullptr;
  bool found_ = false;
  btManifoldArray manifolds_;
};

}  // namespace refinery::detail
