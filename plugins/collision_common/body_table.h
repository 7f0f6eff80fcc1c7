#pragma once
// BodyTable: the backend-independent book-keeping of a collision world — which bodies exist
// (robot links with geometry, named objects), where they are, which object is attached to
// which link, and which pairs are skipped. The Bullet and FCL worlds both keep one and only
// mirror its bodies into their own collision objects, so that both have exactly the same
// semantics (the conformance suite checks them against each other too).

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery {
class RobotModel;
class RobotState;
}  // namespace refinery

namespace refinery::detail {

struct Body {
  std::string name;
  int link = -1;  ///< robot link index for a link body, -1 for an object
  std::vector<PlacedShape> shapes;
  Pose pose = Pose::Identity();  ///< world_T_body
  int attached_link = -1;        ///< objects: the link it is attached to, or -1
  Pose link_T_object = Pose::Identity();
  bool isLink() const { return link >= 0; }
  /// Whether the `padding` setting applies: robot links, and objects while attached (a
  /// held object keeps the gripper's clearance; a placed one rests on its support).
  bool isPadded() const { return isLink() || attached_link >= 0; }
};

class BodyTable {
 public:
  /// One body per robot link that has collision geometry (none without a robot), placed at
  /// the robot's default state.
  explicit BodyTable(std::shared_ptr<const RobotModel> robot);

  const std::shared_ptr<const RobotModel>& robot() const { return robot_; }
  std::size_t size() const { return bodies_.size(); }
  const Body& body(std::size_t id) const { return bodies_[id]; }
  const std::vector<Body>& bodies() const { return bodies_; }
  /// Number of link bodies; they come first (ids 0 .. linkBodyCount()-1).
  std::size_t linkBodyCount() const { return link_body_count_; }

  /// -1 when no body has that name.
  int find(const std::string& name) const;
  /// Like find, but throws Error naming `what` when there is no such body.
  std::size_t require(const std::string& name, const char* what) const;
  /// Whether `name` is a robot link (with or without geometry).
  bool isLinkName(const std::string& name) const;

  /// Appends an object; returns its id. Throws Error when the name is taken (by an object
  /// or a robot link) or a shape is invalid.
  std::size_t addObject(const std::string& name, const std::vector<PlacedShape>& shapes,
                        const Pose& pose);
  /// Erases an object; the ids of later bodies drop by one.
  std::size_t removeObject(const std::string& name);
  std::size_t setObjectPose(const std::string& name, const Pose& pose);

  /// Updates link poses and the poses of attached objects.
  void setRobotState(const RobotState& state);
  std::size_t attach(const std::string& object, const std::string& link, const Pose& link_T_object);
  std::size_t detach(const std::string& object);

  void setAllowed(const std::string& a, const std::string& b, bool allowed);

  /// Whether the pair must be checked: not the same body, not a robot-internal pair the
  /// robot ignores, not allowed by setAllowed, not an attached object and its link.
  bool checked(std::size_t a, std::size_t b) const { return checked_[a * bodies_.size() + b] != 0; }
  /// Changes whenever checked() may have changed (bodies added/removed, attachments,
  /// allowed pairs), so that a backend can refresh what it derives from it.
  std::uint64_t checkedRevision() const { return revision_; }

  /// The clock value at the body's last change of pose (or of what it collides as: attach,
  /// detach). Together with now() it lets a backend keep the verdicts of pairs that did not
  /// move (FreePairCache): a pair tested at now() == t is unchanged while both bodies'
  /// changedAt() <= t.
  std::uint64_t changedAt(std::size_t id) const { return changed_at_[id]; }
  /// Advances with every change of a body; starts at 1.
  std::uint64_t now() const { return clock_; }
  /// Whether the last setRobotState moved the body (it is then synced by the backend).
  bool movedInLastState(std::size_t id) const { return changed_at_[id] == clock_; }

  /// (a, b) names in the normalised order of reports (a < b).
  static std::pair<std::string, std::string> orderedPair(const std::string& a,
                                                         const std::string& b);

 private:
  void rebuildChecked();
  bool robotIgnores(int link_a, int link_b) const;

  std::shared_ptr<const RobotModel> robot_;
  std::vector<Body> bodies_;
  std::size_t link_body_count_ = 0;
  /// World pose of any link (with or without geometry) in the last robot state.
  const Pose& linkPose(int link);

  std::vector<Pose> link_poses_;  // of every link, valid when link_poses_valid_
  Eigen::VectorXd positions_;     // the last robot state's variable values
  bool link_poses_valid_ = true;
  std::set<std::pair<std::string, std::string>> allowed_;     // by name, normalised
  std::set<std::pair<std::string, std::string>> disallowed_;  // overrides the robot's
  std::vector<std::uint8_t> checked_;
  std::uint64_t revision_ = 0;
  void touch(std::size_t id) { changed_at_[id] = ++clock_; }
  std::vector<std::uint64_t> changed_at_;  // parallel to bodies_
  std::uint64_t clock_ = 1;
};

/// Throws Error when a shape has a non-finite or non-positive size or an empty mesh.
void validateShapes(const std::string& body, const std::vector<PlacedShape>& shapes);

}  // namespace refinery::detail
