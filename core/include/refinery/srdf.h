#pragma once
/// @file
/// The SRDF (Semantic Robot Description Format, as MoveIt writes it) as plain data: read
/// with tinyxml2, written back by writeSrdf. RobotModel::load applies a document to the
/// URDF's kinematic tree; generateDisabledPairs (disabled_pairs.h) fills its
/// disable_collisions for a new robot.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "refinery/robot_model.h"

namespace refinery {

/// <group>: any mix of chains, joints, links and subgroups.
struct SrdfGroup {
  std::string name;
  std::vector<std::pair<std::string, std::string>> chains;  ///< (base_link, tip_link)
  std::vector<std::string> joints;
  std::vector<std::string> links;
  std::vector<std::string> subgroups;
  int line = 0;  ///< where it was read, for messages
};

/// <group_state>: values by joint name (one per variable of the joint, e.g. 3 for planar).
struct SrdfGroupState {
  std::string name;
  std::string group;
  std::vector<std::pair<std::string, std::vector<double>>> joint_values;
  int line = 0;
};

/// <virtual_joint>: connects the robot's root link to a fixed frame; type "fixed",
/// "planar" (adds x, y, theta variables) or "floating".
struct SrdfVirtualJoint {
  std::string name;
  std::string type;
  std::string parent_frame;
  std::string child_link;
  int line = 0;
};

/// <disable_collisions>: a link pair never checked against each other.
struct SrdfDisabledPair {
  std::string link1;
  std::string link2;
  std::string reason;  ///< "Adjacent", "Default", "Always", "Never", "User", ...
  int line = 0;        ///< where it was read, for messages (0: built in code)
};

struct SrdfDocument {
  std::string robot_name;
  std::vector<SrdfVirtualJoint> virtual_joints;
  std::vector<SrdfGroup> groups;
  std::vector<SrdfGroupState> group_states;
  std::vector<EndEffector> end_effectors;
  /// The line each of end_effectors was read from, for messages (may be shorter: 0).
  std::vector<int> end_effector_lines;
  /// The line of the <robot> element, for messages.
  int robot_line = 0;
  std::vector<std::string> passive_joints;
  std::vector<SrdfDisabledPair> disabled_pairs;
  /// The file it was read from ("" when built in code), for messages.
  std::string source;
};

/// Reads an SRDF file. Throws ModelError naming the file (and line) when it cannot be read
/// or an element lacks a required attribute. Names are not checked against a URDF here.
SrdfDocument readSrdf(const std::filesystem::path& file);
/// Parses SRDF text; `source` names it in messages.
SrdfDocument parseSrdf(const std::string& xml, const std::string& source);

/// The document as SRDF XML, elements in MoveIt's order.
std::string toSrdfXml(const SrdfDocument& document);
/// Writes toSrdfXml(document) to `file`; throws Error when the file cannot be written.
void writeSrdf(const SrdfDocument& document, const std::filesystem::path& file);

}  // namespace refinery
