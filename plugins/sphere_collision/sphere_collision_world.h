#pragma once
// SphereCollisionWorld: a CollisionWorld for fast robot checks. The robot's links, and the
// objects it holds, are sphere covers (sphere_cover.h: they contain the exact geometry, so
// a state this world calls free is free); every other body stays exact: a sphere meets a
// box, sphere or cylinder in closed form (sphere_simd.h, a SIMD batch of spheres at a
// time), a mesh object as the box around its convex hull (conservative too). Pairs of free
// objects are FCL's, in an FclCollisionWorld that holds those objects: they rarely matter
// to a robot's motion, and FCL has their exact tests.
//
// Many states at once (firstCollidingState, sphere_batch.cpp): the links the varied
// variables move are placed in SIMD lanes, one state per lane (batch_kinematics.h), and
// their spheres meet the primitives and the robot's other parts in those lanes; what the
// variables do not move is checked once for the batch.
//
// The price of covering: distances measured by spheres are lower bounds, short of the
// exact ones by up to about 0.42 x max_radius at a box face (less at edges), and a robot
// may be called in collision within that margin of an obstacle.

#include <cstdint>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "batch_kinematics.h"
#include "body_table_world.h"
#include "collision_settings.h"
#include "fcl_collision_world.h"
#include "sphere_cover.h"
#include "sphere_simd.h"

namespace refinery::detail {

class SphereCollisionWorld final : public BodyTableWorld {
 public:
  SphereCollisionWorld(std::shared_ptr<const RobotModel> robot, const CollisionSettings& settings,
                       double max_radius);

  void addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                 const Pose& pose) override;
  void removeObject(const std::string& name) override;
  bool inCollision(CollisionReport* report = nullptr) override;
  double distance(const std::string& body_a, const std::string& body_b) override;
  long firstCollidingState(RobotState& state, const std::vector<int>& variables,
                           const Eigen::MatrixXd& values) override;
  std::unique_ptr<CollisionWorld> clone() const override;

 private:
  SphereCollisionWorld(const SphereCollisionWorld& other);

  /// What one body of the table is to the queries.
  struct BodyGeometry {
    /// Robot side (links, held objects): the cover in the body frame, and in the world.
    std::shared_ptr<const std::vector<CoverSphere>> cover;
    SphereArrays spheres;       ///< in the world; see spheresOf
    bool spheres_stale = true;  ///< the body moved since `spheres` were placed
    Eigen::Vector3d bound_local = Eigen::Vector3d::Zero();  ///< the cover's bounding sphere
    double bound_radius = 0.0;
    Eigen::Vector3d bound_world = Eigen::Vector3d::Zero();
    /// Free objects: their exact primitives in the world (meshes as hull boxes), with a
    /// bounding sphere per primitive.
    std::vector<Primitive> primitives;
    std::vector<std::pair<Eigen::Vector3d, double>> primitive_bounds;
    std::vector<Pose> primitive_locals;  ///< each primitive's frame in the body frame
  };

  bool robotSide(std::size_t id) const;
  /// The cover of body `id` as it is now (links: padded; objects: padded while attached),
  /// or a free object's primitives.
  void makeCover(std::size_t id);
  /// Places body `id`'s bound (robot side) or primitives (a free object, also in objects_).
  void syncPose(std::size_t id) override;
  /// After an attach or detach: the body's new cover or primitives, and its place in
  /// objects_ (a held object leaves it, a put down one comes back).
  void updatePadding(std::size_t id) override;
  void allowedChanged(const std::string& body_a, const std::string& body_b, bool allowed) override;
  /// The least distance between two bounding spheres: the bodies' (robot side) or a part's
  /// and a primitive's.
  static double boundGap(const Eigen::Vector3d& a, double ra, const Eigen::Vector3d& b, double rb) {
    return (a - b).norm() - ra - rb;
  }
  /// The least signed distance of a robot-side body to another body where it is below
  /// `reach` (else `reach` or more); with `first_hit`, only whether it is (reach - 1 if so,
  /// else reach). `nearest`: the robot-side sphere nearest to a primitive.
  float pairDistance(std::size_t robot_side, std::size_t other, float reach, bool first_hit,
                     std::size_t* nearest);
  /// A robot-side body's spheres in the world, placed now if it moved since.
  const SphereArrays& spheresOf(std::size_t id);
  float threshold(std::size_t a, std::size_t b) const;
  /// threshold() for a robot-side body and a free object.
  float objectThreshold() const;
  /// threshold() for two robot-side bodies.
  float robotThreshold() const;
  /// Whether a robot-side body and another body, a pair that is checked, are nearer than
  /// their threshold (bounding spheres first).
  bool pairCollides(std::size_t robot_side, std::size_t other);
  /// inCollision without a report: the robot side against the free objects and itself.
  bool robotCollides();
  /// robot_ids_, object_ids_ and every_part_checked_ for the table as it is.
  void refreshLayout();

  /// What firstCollidingState walks for one set of varied variables (sphere_batch.cpp).
  struct BatchLayout;
  /// The layout for `variables` as the table is now (rebuilt when either changed).
  const BatchLayout& batchLayout(const std::vector<int>& variables);
  /// Whether the free objects collide with each other (free objects move only when told
  /// to: their verdict is kept until one does).
  bool objectsCollide();
  /// Whether the bodies the layout does not move collide (robot parts with objects and
  /// with each other, objects with each other).
  bool fixedPartCollides(const BatchLayout& layout);
  /// What firstCollidingState placed and checked of the robot's fixed part at its last
  /// call: kept while nothing in the world changed since (the table's clock, its checked
  /// pairs, the free objects) and the variables the batch does not vary are the same, so
  /// that motion after motion of one group places the robot (forward kinematics of every
  /// link) and checks what the group does not move only once.
  struct FixedPart {
    std::shared_ptr<const BatchLayout> layout;  ///< held, so that its address is not reused
    std::tuple<std::uint64_t, std::uint64_t, std::uint64_t> stamp{0, 0, 0};
    Eigen::VectorXd positions;
    std::vector<Pose> link_poses;
    bool collides = false;
  };
  bool fixedPartUnchanged(const BatchLayout& layout, const Eigen::VectorXd& positions) const;
  /// The lanes of one batch that collide: the moved bodies placed at `poses`.
  xsimd::batch_bool<float> collidingLanes(const BatchLayout& layout,
                                          const std::vector<LanePose>& poses,
                                          xsimd::batch_bool<float> valid);

  double max_radius_;
  std::vector<BodyGeometry> geometry_;  ///< parallel to table_.bodies()
  /// Every free (not attached) object, for the object-object pairs.
  std::unique_ptr<FclCollisionWorld> objects_;
  std::uint64_t objects_revision_ = 1;    ///< bumped by every change to the free objects
  std::uint64_t objects_checked_at_ = 0;  ///< the revision objects_collide_ is of
  bool objects_collide_ = false;
  // What robotCollides() walks, rebuilt when bodies or checked pairs change.
  std::pair<std::uint64_t, std::uint64_t> layout_revision_{0, 0};
  std::vector<std::size_t> robot_ids_, object_ids_;
  std::vector<bool> every_part_checked_;  ///< by object_ids_: every robot part is checked
  SphereArrays part_bounds_;              ///< by robot_ids_: each part's bounding sphere
  std::vector<float> bound_distances_;    ///< their distances to one primitive
  // Buffers of pairDistance (a world serves one thread at a time).
  mutable SphereArrays scratch_a_, scratch_b_;
  // Of firstCollidingState: the layout (not copied by clone: rebuilt when first needed),
  // the lanes' values, link poses and moved spheres.
  std::shared_ptr<BatchLayout> batch_layout_;
  FixedPart fixed_part_;
  std::vector<FloatBatch> lane_values_;
  std::vector<LanePose> lane_poses_;
  std::vector<FloatBatch> lane_x_, lane_y_, lane_z_;
  std::vector<std::size_t> near_;  ///< a moved body's spheres near the other of a pair
  /// A free object's primitive and its bounding sphere, in float for the lanes.
  struct PrimitiveRef {
    float x, y, z, extent;
    const Primitive* primitive;
  };
  /// Every free object's, BatchLayout::objects' order; placed with fixed_part_.
  std::vector<PrimitiveRef> primitives_;
  std::vector<std::uint8_t> near_primitive_;
  std::vector<std::uint8_t> placed_;  ///< by moved body: its spheres are in the lanes
};

}  // namespace refinery::detail
