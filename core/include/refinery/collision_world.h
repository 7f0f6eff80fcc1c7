#pragma once
/// @file
/// CollisionWorld: the collision-checking interface. A world holds the robot's links
/// (placed by setRobotState), named objects, and attachments of objects to links.
/// Robot links are named by their link names, objects by the names given to addObject.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery {

class RobotState;

/// One colliding pair. Bodies are robot link names or object names.
struct Contact {
  std::string body_a;
  std::string body_b;
  double depth = 0.0;  ///< penetration depth (>= 0) where the backend reports it
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< a point of contact, world frame
};

struct CollisionReport {
  std::vector<Contact> contacts;  ///< every colliding pair, each once
  void clear() { contacts.clear(); }
  bool involves(const std::string& body) const;
};

/// Thread-safety: an instance is used by one thread at a time; clone() gives each thread
/// its own copy (objects, poses, attachments and allowed pairs are copied).
class CollisionWorld {
 public:
  CollisionWorld() = default;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;
  virtual ~CollisionWorld();

  /// Places the robot's links (and attached objects) at the state's link poses.
  virtual void setRobotState(const RobotState& state) = 0;

  /// Adds a named body made of shapes at a world pose. Throws Error if the name is taken.
  virtual void addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                         const Pose& pose) = 0;
  virtual void removeObject(const std::string& name) = 0;
  virtual bool hasObject(const std::string& name) const = 0;
  virtual void setObjectPose(const std::string& name, const Pose& pose) = 0;
  virtual Pose objectPose(const std::string& name) const = 0;

  /// The object then moves rigidly with `link`, at link_T_object relative to it. Collisions
  /// between the object and that link are ignored while attached.
  virtual void attachObject(const std::string& object, const std::string& link,
                            const Pose& link_T_object) = 0;
  /// The object stays where it is now, in the world frame.
  virtual void detachObject(const std::string& object) = 0;

  /// Allows (ignores) or disallows collisions between two bodies, on top of the robot's
  /// own allowed pairs (SRDF, adjacent links). Either name may be a link or an object.
  virtual void setCollisionAllowed(const std::string& body_a, const std::string& body_b,
                                   bool allowed) = 0;

  /// True when any pair that is not allowed is in contact. With a report, every colliding
  /// pair is listed (needed for symbolic "obstructs" facts); without, it may stop early.
  virtual bool inCollision(CollisionReport* report = nullptr) = 0;

  /// Many states of the robot at once, e.g. those along one motion: `state` with its
  /// `variables` set to each column of `values` (one row per variable) in turn. Returns the
  /// index of the first column at which any pair that is not allowed is in contact, or -1
  /// when none is. Afterwards `state` holds some column's values (or its own) and the
  /// robot stands somewhere in the batch: set it again before other queries. The default
  /// places each column and asks inCollision() until one collides; a world may check
  /// several states at once (the "spheres" plugin does, a SIMD lane per state).
  virtual long firstCollidingState(RobotState& state, const std::vector<int>& variables,
                                   const Eigen::MatrixXd& values);

  /// Distance between two bodies; 0 or negative (penetration depth) when touching.
  virtual double distance(const std::string& body_a, const std::string& body_b) = 0;

  virtual std::unique_ptr<CollisionWorld> clone() const = 0;
};

}  // namespace refinery
