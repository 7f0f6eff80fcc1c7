#pragma once
// BodyTableWorld: the part of a CollisionWorld the collision plugins share. It keeps the
// BodyTable (bodies, poses, attachments, allowed pairs) and the settings, and answers every
// call that only changes or reads the table; a subclass mirrors the bodies into its
// library's objects through its hooks (syncPose, updatePadding, allowedChanged) and does the
// queries.

#include <memory>
#include <string>

#include "body_table.h"
#include "collision_settings.h"
#include "refinery/collision_world.h"
#include "self_clearance_scope.h"

namespace refinery::detail {

class BodyTableWorld : public CollisionWorld {
 public:
  void setRobotState(const RobotState& state) final;
  bool hasObject(const std::string& name) const final;
  void setObjectPose(const std::string& name, const Pose& pose) final;
  Pose objectPose(const std::string& name) const final;
  void attachObject(const std::string& object, const std::string& link,
                    const Pose& link_T_object) final;
  void detachObject(const std::string& object) final;
  void setCollisionAllowed(const std::string& body_a, const std::string& body_b,
                           bool allowed) final;

 protected:
  BodyTableWorld(BodyTable table, const CollisionSettings& settings)
      : table_(std::move(table)),
        settings_(settings),
        self_scope_(table_.robot().get(), settings_.self_padding_groups) {}

  /// Puts body `id`'s objects where the table has it now.
  virtual void syncPose(std::size_t id) = 0;
  /// After an attach or detach: gives body `id` its padded or its unpadded geometry
  /// (Body::isPadded), when the settings pad.
  virtual void updatePadding(std::size_t id) = 0;
  /// After setCollisionAllowed changed the table (for a subclass that keeps pairs of its own).
  virtual void allowedChanged(const std::string& /*body_a*/, const std::string& /*body_b*/,
                              bool /*allowed*/) {}
  /// A report's contacts in the order both plugins give them: by body pair.
  static void sortContacts(CollisionReport& report);

  BodyTable table_;
  CollisionSettings settings_;
  SelfClearanceScope self_scope_;  ///< which robot pairs keep self_padding (the rest: bare)
};

}  // namespace refinery::detail
