// SphereCollisionWorld::firstCollidingState: many states of the robot checked at once, one
// per SIMD lane. Only the bodies the varied variables move (the "moved" bodies: their links
// and the objects those links hold) differ between the states; they are placed in lanes
// by BatchKinematics, and each of their spheres meets, in all lanes at once, the free
// objects' primitives, the spheres of the robot's parts that stay where they are, and the
// spheres of the other moved bodies. What does not move is checked once per call.
#include <algorithm>
#include <cmath>

#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "sphere_collision_world.h"

namespace refinery::detail {

namespace {

using LaneMask = xsimd::batch_bool<float>;

/// Float rounding of the lanes' kinematics (batch_kinematics.h) on top of the sphere tests'
/// own: a lane calls a pair "near" this much sooner than one state alone would, so that a
/// motion checked in lanes stays on the safe side of the same states checked one by one.
constexpr float kLaneSlack = 1e-5f;

/// Each lane's index, 0 .. kLanes - 1.
FloatBatch laneIndex() {
  alignas(64) float index[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) index[l] = static_cast<float>(l);
  return FloatBatch::load_aligned(index);
}

/// The index of the lowest set lane, or -1.
int lowestLane(const LaneMask& mask) {
  alignas(64) bool lanes[kLanes];
  mask.store_aligned(lanes);
  for (std::size_t l = 0; l < kLanes; ++l)
    if (lanes[l]) return static_cast<int>(l);
  return -1;
}

}  // namespace

/// A moved body: its cover in the frame of the link that carries it.
struct MovedBody {
  std::size_t id = 0;
  int link = -1;
  std::vector<float> x, y, z, r;  ///< the cover's spheres in the link frame
  float bound[3] = {0, 0, 0};     ///< the cover's bounding sphere, link frame
  float bound_radius = 0.0f;
  std::size_t first_sphere = 0;  ///< where its spheres start in the lane arrays
  /// The free objects' primitives it is checked against: indices into the call's
  /// primitive array (BatchLayout::objects' primitives in order).
  std::vector<std::uint32_t> primitives;
  std::vector<std::size_t> fixed_parts;     ///< robot parts that do not move
  std::vector<std::size_t> moved_partners;  ///< later entries of `moved`
  float robot_limit = 0.0f;                 ///< threshold() against another robot part
  bool reaches_objects = true;  ///< every sphere's r + the objects' threshold is positive
};

struct SphereCollisionWorld::BatchLayout {
  std::vector<int> variables;
  std::uint64_t revision = 0;
  std::size_t bodies = 0;
  BatchKinematics kinematics;
  std::vector<MovedBody> moved;
  std::vector<std::size_t> fixed_robot;  ///< robot-side bodies that do not move
  std::vector<std::size_t> objects;      ///< free objects
  std::size_t spheres = 0;               ///< of all moved bodies
  std::vector<bool> varied;              ///< by robot variable: one of `variables`
  BatchLayout(const RobotModel& model, std::vector<int> vars)
      : variables(std::move(vars)), kinematics(model, variables) {}
};

const SphereCollisionWorld::BatchLayout& SphereCollisionWorld::batchLayout(
    const std::vector<int>& variables) {
  if (batch_layout_ && batch_layout_->variables == variables &&
      batch_layout_->revision == table_.checkedRevision() && batch_layout_->bodies == table_.size())
    return *batch_layout_;
  auto layout = std::make_shared<BatchLayout>(*table_.robot(), variables);
  layout->revision = table_.checkedRevision();
  layout->varied.assign(static_cast<std::size_t>(table_.robot()->variableCount()), false);
  for (int v : variables) layout->varied[static_cast<std::size_t>(v)] = true;
  layout->bodies = table_.size();
  const BatchKinematics& kin = layout->kinematics;
  for (std::size_t id = 0; id < table_.size(); ++id) {
    const Body& body = table_.body(id);
    if (!robotSide(id)) {
      layout->objects.push_back(id);
      continue;
    }
    const int link = body.isLink() ? body.link : body.attached_link;
    if (!kin.supported() || !kin.moves(link)) {
      layout->fixed_robot.push_back(id);
      continue;
    }
    MovedBody m;
    m.id = id;
    m.link = link;
    const Pose link_T_body = body.isLink() ? Pose::Identity() : body.link_T_object;
    for (const CoverSphere& s : *geometry_[id].cover) {
      const Eigen::Vector3d c = link_T_body * s.center;
      m.x.push_back(static_cast<float>(c.x()));
      m.y.push_back(static_cast<float>(c.y()));
      m.z.push_back(static_cast<float>(c.z()));
      m.r.push_back(static_cast<float>(s.radius));
    }
    const Eigen::Vector3d b = link_T_body * geometry_[id].bound_local;
    for (int k = 0; k < 3; ++k) m.bound[k] = static_cast<float>(b[k]);
    m.bound_radius = static_cast<float>(geometry_[id].bound_radius);
    m.first_sphere = layout->spheres;
    m.robot_limit = robotThreshold() + kLaneSlack;
    for (float r : m.r)
      m.reaches_objects = m.reaches_objects && r + objectThreshold() + kLaneSlack > 0.0f;
    layout->spheres += m.x.size();
    layout->moved.push_back(std::move(m));
  }
  for (std::size_t i = 0; i < layout->moved.size(); ++i) {
    MovedBody& m = layout->moved[i];
    std::uint32_t first = 0;
    for (std::size_t o : layout->objects) {
      const auto count = static_cast<std::uint32_t>(geometry_[o].primitives.size());
      if (table_.checked(m.id, o))
        for (std::uint32_t p = 0; p < count; ++p) m.primitives.push_back(first + p);
      first += count;
    }
    for (std::size_t f : layout->fixed_robot)
      if (table_.checked(m.id, f)) m.fixed_parts.push_back(f);
    for (std::size_t j = i + 1; j < layout->moved.size(); ++j)
      if (table_.checked(m.id, layout->moved[j].id)) m.moved_partners.push_back(j);
  }
  batch_layout_ = std::move(layout);
  return *batch_layout_;
}

bool SphereCollisionWorld::fixedPartCollides(const BatchLayout& layout) {
  if (objectsCollide()) return true;
  for (std::size_t i = 0; i < layout.fixed_robot.size(); ++i) {
    const std::size_t a = layout.fixed_robot[i];
    for (std::size_t o : layout.objects)
      if (pairCollides(a, o)) return true;
    for (std::size_t j = i + 1; j < layout.fixed_robot.size(); ++j)
      if (pairCollides(a, layout.fixed_robot[j])) return true;
  }
  return false;
}

LaneMask SphereCollisionWorld::collidingLanes(const BatchLayout& layout,
                                              const std::vector<LanePose>& poses, LaneMask valid) {
  // Every moved body's bound in the lanes now; its spheres only once a test needs them
  // (most bodies come near nothing in most states, and their bounds say so).
  lane_x_.resize(layout.spheres + layout.moved.size());
  lane_y_.resize(lane_x_.size());
  lane_z_.resize(lane_x_.size());
  placed_.assign(layout.moved.size(), 0);
  for (std::size_t i = 0; i < layout.moved.size(); ++i) {
    const MovedBody& m = layout.moved[i];
    const std::size_t b = layout.spheres + i;
    poses[static_cast<std::size_t>(m.link)].apply(m.bound[0], m.bound[1], m.bound[2], lane_x_[b],
                                                  lane_y_[b], lane_z_[b]);
  }
  const auto place = [&](std::size_t i) {
    if (placed_[i]) return;
    placed_[i] = 1;
    const MovedBody& m = layout.moved[i];
    const LanePose& pose = poses[static_cast<std::size_t>(m.link)];
    for (std::size_t k = 0; k < m.x.size(); ++k) {
      const std::size_t at = m.first_sphere + k;
      pose.apply(m.x[k], m.y[k], m.z[k], lane_x_[at], lane_y_[at], lane_z_[at]);
    }
  };
  LaneMask hit(false);
  const LaneMask first_lane = laneIndex() == FloatBatch(0.0f);
  // Done once the first lane collides (no earlier state is left to decide) or every lane does.
  const auto decided = [&] { return xsimd::any(hit & first_lane) || xsimd::all(hit | !valid); };
  const float to_objects = objectThreshold() + kLaneSlack;
  const auto open = [&](const LaneMask& near) { return xsimd::any(near & valid & !hit); };
  for (std::size_t i = 0; i < layout.moved.size(); ++i) {
    const MovedBody& m = layout.moved[i];
    const std::size_t b = layout.spheres + i;
    const FloatBatch &bx = lane_x_[b], &by = lane_y_[b], &bz = lane_z_[b];
    // Its spheres, k from first_sphere on.
    const auto xs = [&](std::size_t k) -> const FloatBatch& { return lane_x_[m.first_sphere + k]; };
    const auto ys = [&](std::size_t k) -> const FloatBatch& { return lane_y_[m.first_sphere + k]; };
    const auto zs = [&](std::size_t k) -> const FloatBatch& { return lane_z_[m.first_sphere + k]; };
    // First which primitives come near the body's bound in an open lane (one pass without
    // branches), then its spheres against those.
    const LaneMask open_now = valid & !hit;
    near_primitive_.resize(m.primitives.size());
    for (std::size_t q = 0; q < m.primitives.size(); ++q) {
      const PrimitiveRef& p = primitives_[m.primitives[q]];
      near_primitive_[q] = xsimd::any(
          withinReach(bx, by, bz, p.x, p.y, p.z, m.bound_radius + p.extent + to_objects) &
          open_now);
    }
    for (std::size_t q = 0; q < m.primitives.size(); ++q) {
      if (!near_primitive_[q]) continue;
      place(i);
      const Primitive& primitive = *primitives_[m.primitives[q]].primitive;
      if (primitive.kind == Primitive::Kind::Cylinder || !m.reaches_objects) {
        for (std::size_t k = 0; k < m.x.size(); ++k)
          hit = hit | (signedDistance(xs(k), ys(k), zs(k), FloatBatch(m.r[k]), primitive) <
                       FloatBatch(to_objects));
      } else {
        const PrimitiveLanes lanes(primitive);
        const float grow = primitive.kind == Primitive::Kind::Sphere ? primitive.half[0] : 0.0f;
        for (std::size_t k = 0; k < m.x.size(); ++k) {
          const float reach = m.r[k] + to_objects + grow;
          hit = hit | lanes.within(xs(k), ys(k), zs(k), FloatBatch(reach * reach));
        }
      }
      if (decided()) return hit & valid;
    }
    // Robot pairs: only the spheres of each that come near the other's bound in a lane
    // that is still open meet each other.
    const float limit = m.robot_limit;
    for (std::size_t f : m.fixed_parts) {
      const BodyGeometry& g = geometry_[f];
      const float fx = static_cast<float>(g.bound_world.x()),
                  fy = static_cast<float>(g.bound_world.y()),
                  fz = static_cast<float>(g.bound_world.z()),
                  fr = static_cast<float>(g.bound_radius);
      if (!open(withinReach(bx, by, bz, fx, fy, fz, m.bound_radius + fr + limit))) continue;
      place(i);
      near_.clear();
      for (std::size_t k = 0; k < m.x.size(); ++k)
        if (open(withinReach(xs(k), ys(k), zs(k), fx, fy, fz, m.r[k] + fr + limit)))
          near_.push_back(k);
      if (near_.empty()) continue;
      const SphereArrays& other = spheresOf(f);
      for (std::size_t j = 0; j < other.count; ++j) {
        const float ox = other.x[j], oy = other.y[j], oz = other.z[j];
        if (!open(withinReach(bx, by, bz, ox, oy, oz, m.bound_radius + other.r[j] + limit)))
          continue;
        for (const std::size_t k : near_)
          hit = hit | withinReach(xs(k), ys(k), zs(k), ox, oy, oz, m.r[k] + other.r[j] + limit);
      }
      if (decided()) return hit & valid;
    }
    for (std::size_t partner : m.moved_partners) {
      const MovedBody& n = layout.moved[partner];
      const std::size_t nb = layout.spheres + partner;
      const FloatBatch &nx = lane_x_[nb], &ny = lane_y_[nb], &nz = lane_z_[nb];
      if (!open(withinReach(bx, by, bz, nx, ny, nz, m.bound_radius + n.bound_radius + limit)))
        continue;
      place(i);
      place(partner);
      near_.clear();
      for (std::size_t k = 0; k < m.x.size(); ++k)
        if (open(withinReach(xs(k), ys(k), zs(k), nx, ny, nz, m.r[k] + n.bound_radius + limit)))
          near_.push_back(k);
      if (near_.empty()) continue;
      for (std::size_t j = 0; j < n.x.size(); ++j) {
        const std::size_t at = n.first_sphere + j;
        const FloatBatch &jx = lane_x_[at], &jy = lane_y_[at], &jz = lane_z_[at];
        if (!open(withinReach(jx, jy, jz, bx, by, bz, n.r[j] + m.bound_radius + limit))) continue;
        for (const std::size_t k : near_)
          hit = hit | withinReach(xs(k), ys(k), zs(k), jx, jy, jz, m.r[k] + n.r[j] + limit);
      }
      if (decided()) return hit & valid;
    }
  }
  return hit & valid;
}

bool SphereCollisionWorld::fixedPartUnchanged(const BatchLayout& layout,
                                              const Eigen::VectorXd& positions) const {
  const FixedPart& fixed = fixed_part_;
  if (fixed.layout.get() != &layout || fixed.positions.size() != positions.size()) return false;
  if (fixed.stamp != std::make_tuple(table_.now(), table_.checkedRevision(), objects_revision_))
    return false;
  for (Eigen::Index v = 0; v < positions.size(); ++v)
    if (!layout.varied[static_cast<std::size_t>(v)] && positions[v] != fixed.positions[v])
      return false;
  return true;
}

long SphereCollisionWorld::firstCollidingState(RobotState& state, const std::vector<int>& variables,
                                               const Eigen::MatrixXd& values) {
  if (values.rows() != static_cast<Eigen::Index>(variables.size()))
    throw Error("firstCollidingState: " + std::to_string(values.rows()) + " rows for " +
                std::to_string(variables.size()) + " variables");
  if (values.cols() == 0) return -1;
  if (!table_.robot()) throw Error("firstCollidingState: this collision world has no robot");
  const BatchLayout& layout = batchLayout(variables);
  if (!layout.kinematics.supported())
    return CollisionWorld::firstCollidingState(state, variables, values);
  // The robot at the first state: what does not move is where it stays for all of them.
  for (std::size_t i = 0; i < variables.size(); ++i)
    state.setPosition(variables[i], values(static_cast<Eigen::Index>(i), 0));
  if (!fixedPartUnchanged(layout, state.positions())) {
    setRobotState(state);
    FixedPart& fixed = fixed_part_;
    fixed.collides = fixedPartCollides(layout);
    fixed.link_poses = state.linkPoses();
    fixed.positions = state.positions();
    fixed.layout = batch_layout_;
    fixed.stamp = {table_.now(), table_.checkedRevision(), objects_revision_};
    // The free objects' primitives and their bounds in float: they stay where they are
    // while the stamp does.
    primitives_.clear();
    for (std::size_t o : layout.objects) {
      const BodyGeometry& g = geometry_[o];
      for (std::size_t p = 0; p < g.primitives.size(); ++p) {
        const auto& [center, extent] = g.primitive_bounds[p];
        primitives_.push_back({static_cast<float>(center.x()), static_cast<float>(center.y()),
                               static_cast<float>(center.z()), static_cast<float>(extent),
                               &g.primitives[p]});
      }
    }
  }
  if (fixed_part_.collides) return 0;
  const std::vector<Pose>& poses = fixed_part_.link_poses;
  const Eigen::VectorXd& positions = fixed_part_.positions;
  lane_values_.resize(variables.size());
  alignas(64) float column[kLanes];
  const auto count = static_cast<std::size_t>(values.cols());
  for (std::size_t first = 0; first < count; first += kLanes) {
    const std::size_t used = std::min(kLanes, count - first);
    for (std::size_t i = 0; i < variables.size(); ++i) {
      for (std::size_t l = 0; l < kLanes; ++l) {  // unused lanes repeat the last state
        const std::size_t c = first + std::min(l, used - 1);
        column[l] =
            static_cast<float>(values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)));
      }
      lane_values_[i] = FloatBatch::load_aligned(column);
    }
    layout.kinematics.compute(lane_values_, poses, positions, lane_poses_);
    const LaneMask valid = laneIndex() < FloatBatch(static_cast<float>(used));
    const int lane = lowestLane(collidingLanes(layout, lane_poses_, valid));
    if (lane >= 0) return static_cast<long>(first) + lane;
  }
  return -1;
}

}  // namespace refinery::detail
