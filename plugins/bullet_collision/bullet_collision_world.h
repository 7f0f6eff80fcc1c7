#pragma once
// BulletCollisionWorld: a CollisionWorld on Bullet's collision algorithms. One
// btCollisionObject per body (a btCompoundShape when a body has several shapes or an
// offset one); boxes, spheres and cylinders are native Bullet shapes, meshes are convex
// hulls (btConvexHullShape). The pairs to test come from a broadphase of its own
// (MovedBodyBroadphase: only the bodies that moved since the last query are re-boxed and
// re-tested, and only checked pairs are kept), and each pair runs the algorithm Bullet's
// dispatcher picks for its shapes (kept in PairAlgorithms), as btCollisionWorld would but
// without its broadphase and pair cache. Pairs that were free and have not moved since are
// skipped (FreePairCache).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "body_table_world.h"
#include "free_pair_cache.h"
#include "moved_body_broadphase.h"
#include "pair_algorithms.h"

namespace refinery::detail {

class BulletCollisionWorld final : public BodyTableWorld {
 public:
  BulletCollisionWorld(std::shared_ptr<const RobotModel> robot, const CollisionSettings& settings);
  ~BulletCollisionWorld() override;

  void addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                 const Pose& pose) override;
  void removeObject(const std::string& name) override;
  bool inCollision(CollisionReport* report = nullptr) override;
  double distance(const std::string& body_a, const std::string& body_b) override;
  std::unique_ptr<CollisionWorld> clone() const override;

  /// Immutable Bullet shapes of one body, shared between clones.
  struct Geometry;

 private:
  struct BodyObject {
    std::shared_ptr<const Geometry> geometry;  ///< in use (padded or not, see Body::isPadded)
    /// Objects with padding > 0: each variant once built, so that attaching and detaching
    /// again only swaps (shared with clones).
    std::shared_ptr<const Geometry> unpadded, padded;
    std::shared_ptr<const Geometry> self_padded, bare;  ///< robot parts: see selfGeometry
    std::unique_ptr<btCollisionObject> object;          // null for a body without shapes
  };

  BulletCollisionWorld(const BulletCollisionWorld& other, int /*clone tag*/);
  void createWorld();
  BodyObject makeObject(std::size_t id, std::shared_ptr<const Geometry> geometry);
  void updatePadding(std::size_t id) override;
  void syncPose(std::size_t id) override;
  /// Gives the body's tight box to the broadphase.
  void updateBox(std::size_t id);
  /// The body's shapes padded by self_padding / 2, or bare (`clearance` false); each built
  /// once, then shared with clones.
  const Geometry& selfGeometry(std::size_t id, bool clearance);
  /// For two robot parts whose padded shapes touch: whether their self geometries
  /// collide (the bare shapes are closer than self_padding, or, for a pair outside
  /// self_padding_groups, overlap), and how deep.
  bool selfClearanceViolated(std::size_t a, std::size_t b, double* depth);
  /// The deepest contact between two geometries, by the narrowphase inCollision uses.
  double deepestContact(const Geometry& ga, const Pose& pa, const Geometry& gb, const Pose& pb);
  /// Narrowphase of one checked pair (a < b) whose boxes overlap: records a contact.
  void processPair(std::size_t a, std::size_t b);
  /// Whether the contacts of the pair's last processCollision are a collision, and the
  /// deepest one's depth and point.
  bool deepestOfManifolds(double* depth, btVector3* point);

  // Declaration order matters: the algorithms are freed first (into the dispatcher's
  // pool, their manifolds naming the objects), then the objects, then the dispatcher.
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  btDispatcherInfo dispatch_info_;
  std::vector<BodyObject> objects_;             // parallel to table_.bodies()
  std::unique_ptr<PairAlgorithms> algorithms_;  // by body id
  MovedBodyBroadphase broadphase_;              // by body id
  std::uint64_t checked_revision_ = 0;          // table_.checkedRevision() the broadphase reflects
  FreePairCache free_pairs_;                    // by body id
  std::uint64_t aabbs_at_ = 0;                  // table_.now() when the boxes were last updated

  // Per-query state, kept to avoid allocations in the loop.
  CollisionReport* report_ = nullptr;
  bool found_ = false;
  btManifoldArray manifolds_;
};

}  // namespace refinery::detail
