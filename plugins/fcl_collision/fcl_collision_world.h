#pragma once
// FclCollisionWorld: a CollisionWorld on FCL. One fcl::CollisionObject per shape (FCL has
// no compound shape), all in one DynamicAABBTreeCollisionManager; the broadphase callback
// skips pairs of the same body and pairs the BodyTable does not check before running the
// narrowphase. Boxes, spheres and cylinders are FCL primitives; meshes are fcl::Convex
// hulls (mesh_as: convex_hull, the same hull the Bullet plugin uses) or triangle surfaces
// in a BVHModel<OBBRSS> (mesh_as: mesh). Only moved bodies are re-boxed (tight boxes, see
// TightObject), and shape pairs that were free and have not moved since are skipped
// (FreePairCache).

#include <memory>
#include <string>
#include <vector>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include "body_table_world.h"
#include "free_pair_cache.h"

namespace refinery::detail {

class FclCollisionWorld final : public BodyTableWorld {
 public:
  FclCollisionWorld(std::shared_ptr<const RobotModel> robot, const CollisionSettings& settings);
  ~FclCollisionWorld() override;

  void addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                 const Pose& pose) override;
  void removeObject(const std::string& name) override;
  bool inCollision(CollisionReport* report = nullptr) override;
  double distance(const std::string& body_a, const std::string& body_b) override;
  std::unique_ptr<CollisionWorld> clone() const override;

  /// One FCL geometry and its place in the body frame; immutable, shared between clones.
  struct Part {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Pose origin;
  };
  using Geometry = std::vector<Part>;

 private:
  /// A CollisionObject whose world box is the rotated local box (see setPose), not FCL's
  /// box around the bounding sphere: that one is loose for long links (the PR2's arm
  /// segments) and let many pairs through to GJK that tight boxes keep apart.
  struct ShapeObject;
  struct TightObject : fcl::CollisionObjectd {
    using fcl::CollisionObjectd::CollisionObjectd;
    void setPose(const Pose& world_T_shape);
    /// The shape it is (also its user data): read in the broadphase's inner loop, where
    /// getUserData() is a call into libfcl per pair.
    const ShapeObject* shape = nullptr;
    /// Its leaf in the manager's tree (found after the tree last changed shape).
    fcl::DynamicAABBTreeCollisionManagerd::DynamicAABBNode* leaf = nullptr;
    /// Gives the leaf this object's box and refits the leaf's ancestors.
    void refitLeaf();
  };
  struct ShapeObject {
    std::unique_ptr<TightObject> object;
    Pose origin;
    std::size_t body = 0;
    std::size_t slot = 0;  ///< its index in free_pairs_ (shapes numbered over all bodies)
  };
  struct BodyObjects {
    std::shared_ptr<const Geometry> geometry;  ///< in use (padded or not, see Body::isPadded)
    /// Objects with padding > 0: each variant once built, so that attaching and detaching
    /// again only swaps (shared with clones).
    std::shared_ptr<const Geometry> unpadded, padded;
    std::shared_ptr<const Geometry> self_padded;  ///< robot parts: padded by self_padding / 2
    std::shared_ptr<const Geometry> bare;         ///< robot parts outside self_padding_groups
    std::vector<std::unique_ptr<ShapeObject>> shapes;
  };

  BodyObjects makeObjects(std::size_t id, std::shared_ptr<const Geometry> geometry);
  void updatePadding(std::size_t id) override;
  void syncPose(std::size_t id) override;
  /// The tree's boxes after bodies moved: FCL's update() after objects were registered,
  /// else only the moved shapes' leaves and their ancestors.
  void updateTree();
  /// The body's shapes padded by self_padding / 2, or bare (`clearance` false); each built
  /// once, then shared with clones.
  const Geometry& selfGeometry(std::size_t id, bool clearance);
  /// For two robot parts whose padded shapes touch: whether their shapes padded by
  /// self_padding / 2 collide (the bare shapes are closer than self_padding; for a pair
  /// outside self_padding_groups, whether the bare shapes overlap), how deep.
  bool selfClearanceViolated(std::size_t a, std::size_t b, double* depth);
  /// One pair of shapes whose boxes overlap; true when the query can stop.
  bool onPair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2);

  std::vector<BodyObjects> objects_;  // parallel to table_.bodies()
  fcl::DynamicAABBTreeCollisionManagerd manager_;
  bool manager_dirty_ = true;
  bool registrations_changed_ = true;  // objects (un)registered since the leaves were found
  std::uint64_t boxes_at_ = 0;         // table_.now() when the tree's boxes were last set
  FreePairCache free_pairs_;           // by ShapeObject::slot
  std::uint64_t slots_revision_ = 0;   // table_.checkedRevision() the slots were numbered for

  // Per-query state, kept to avoid allocations in the loop.
  CollisionReport* report_ = nullptr;
  bool found_ = false;
  std::vector<std::pair<std::size_t, std::size_t>> reported_;
  fcl::CollisionRequestd request_;
  fcl::CollisionResultd result_;
};

}  // namespace refinery::detail
