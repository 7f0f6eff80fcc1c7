#include "body_table_world.h"

#include <algorithm>
#include <tuple>

#include "refinery/error.h"

namespace refinery::detail {

void BodyTableWorld::setRobotState(const RobotState& state) {
  table_.setRobotState(state);
  for (std::size_t i = 0; i < table_.size(); ++i)
    if (table_.movedInLastState(i)) syncPose(i);
}

bool BodyTableWorld::hasObject(const std::string& name) const {
  const int id = table_.find(name);
  return id >= 0 && !table_.body(static_cast<std::size_t>(id)).isLink();
}

void BodyTableWorld::setObjectPose(const std::string& name, const Pose& pose) {
  syncPose(table_.setObjectPose(name, pose));
}

Pose BodyTableWorld::objectPose(const std::string& name) const {
  const std::size_t id = table_.require(name, "objectPose");
  if (table_.body(id).isLink()) throw Error("objectPose: '" + name + "' is a robot link");
  return table_.body(id).pose;
}

void BodyTableWorld::attachObject(const std::string& object, const std::string& link,
                                  const Pose& link_T_object) {
  const std::size_t id = table_.attach(object, link, link_T_object);
  updatePadding(id);
  syncPose(id);
}

void BodyTableWorld::detachObject(const std::string& object) {
  const std::size_t id = table_.detach(object);
  updatePadding(id);
  syncPose(id);
}

void BodyTableWorld::setCollisionAllowed(const std::string& body_a, const std::string& body_b,
                                         bool allowed) {
  table_.setAllowed(body_a, body_b, allowed);
  allowedChanged(body_a, body_b, allowed);
}

void BodyTableWorld::sortContacts(CollisionReport& report) {
  std::sort(report.contacts.begin(), report.contacts.end(), [](const Contact& x, const Contact& y) {
    return std::tie(x.body_a, x.body_b) < std::tie(y.body_a, y.body_b);
  });
}

}  // namespace refinery::detail
