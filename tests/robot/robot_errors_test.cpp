// Bad robot files: each error is a ModelError whose message names the file at fault.
#include <gtest/gtest.h>

#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "temp_files.h"

namespace refinery {
namespace {

using test::TempDir;

std::string loadError(const std::filesystem::path& urdf, const RobotLoadOptions& options = {}) {
  try {
    RobotModel::load(urdf, options);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string arm(const std::string& limit, const std::string& geometry = "<box size=\"1 1 1\"/>") {
  return R"(<robot name="arm"><link name="a"/><link name="b"><collision><geometry>)" + geometry +
         R"(</geometry></collision></link>
  <joint name="hinge" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>)" +
         limit + "</joint></robot>";
}

TEST(RobotErrors, MissingFile) {
  const std::string message = loadError("/nonexistent/folder/ghost.urdf");
  EXPECT_NE(message.find("ghost.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
}

TEST(RobotErrors, MalformedXmlReportsUrdfdomsMessage) {
  TempDir dir;
  const auto urdf = dir.write("broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot");
  const std::string message = loadError(urdf);
  EXPECT_EQ(message.rfind(urdf.string() + ": ", 0), 0u) << message;
  EXPECT_GT(message.size(), urdf.string().size() + 10) << message;  // urdfdom's explanation
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(RobotErrors, NanLimitNamesFileAndJoint) {
  TempDir dir;
  const auto urdf =
      dir.write("nan.urdf", arm(R"(<limit lower="nan" upper="1" effort="1" velocity="1"/>)"));
  const std::string message = loadError(urdf);
  EXPECT_NE(message.find("nan.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("hinge"), std::string::npos) << message;  // urdfdom rejects it first
}

TEST(RobotErrors, MissingMeshNamesUriAndFoldersTried) {
  TempDir dir;
  const auto urdf =
      dir.write("meshy.urdf", arm(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)",
                                  R"(<mesh filename="package://my_robot/meshes/part.stl"/>)"));
  RobotLoadOptions options;
  options.mesh_search_path = {"/opt/extra_meshes"};
  const std::string message = loadError(urdf, options);
  EXPECT_NE(message.find("meshy.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("link 'b'"), std::string::npos) << message;
  EXPECT_NE(message.find("package://my_robot/meshes/part.stl"), std::string::npos) << message;
  EXPECT_NE(message.find(dir.path().string()), std::string::npos) << message;
  EXPECT_NE(message.find("/opt/extra_meshes"), std::string::npos) << message;
  // Without meshes the same file loads.
  options.load_meshes = false;
  EXPECT_NO_THROW(RobotModel::load(urdf, options));
}

TEST(RobotErrors, UnknownGroupListsKnownOnes) {
  TempDir dir;
  const auto urdf =
      dir.write("g.urdf", arm(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)"));
  dir.write("g.srdf",
            R"(<robot name="arm"><group name="hand"><joint name="hinge"/></group></robot>)");
  const auto model = RobotModel::load(urdf);
  try {
    model->group("legs");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("g.srdf"), std::string::npos) << message;
    EXPECT_NE(message.find("'legs'"), std::string::npos) << message;
    EXPECT_NE(message.find("hand"), std::string::npos) << message;
  }
  EXPECT_THROW(model->groupState("hand", "open"), ModelError);
}

TEST(RobotErrors, BadSrdfElementsNameFileAndLine) {
  TempDir dir;
  const auto urdf =
      dir.write("s.urdf", arm(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<robot name=\"arm\">\n<group name=\"g\"><chain base_link=\"b\" "
       "tip_link=\"a\"/></group></robot>",
       "s.srdf:2: group 'g': chain tip_link 'a' is not below base_link 'b'"},
      {"<robot name=\"arm\">\n<group name=\"g\"><joint name=\"elbow\"/></group></robot>",
       "s.srdf:2: group 'g': 'elbow' is not a joint"},
      {"<robot name=\"arm\">\n\n<group name=\"g\"><group name=\"g\"/></group></robot>",
       "s.srdf:3: group 'g' contains itself"},
      {"<robot name=\"arm\"><disable_collisions link1=\"a\" link2=\"zz\"/></robot>",
       "'zz' is not a link"},
      {"<robot name=\"arm\">\n<group_state name=\"up\" group=\"nope\"/></robot>",
       "s.srdf:2: group_state 'up': group 'nope' is not defined"},
      {"<robot name=\"arm\"><group name=\"g\">", "s.srdf:1: malformed SRDF XML"},
      {"<robot name=\"arm\">\n<virtual_joint name=\"v\" type=\"planar\" parent_frame=\"w\" "
       "child_link=\"b\"/></robot>",
       "s.srdf:2: virtual_joint 'v': child_link 'b' is not the URDF's root link 'a'"},
  };
  for (const auto& [srdf, expected] : cases) {
    dir.write("s.srdf", srdf);
    const std::string message = loadError(urdf);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "expected '" << expected << "' in: " << message;
    EXPECT_NE(message.find((dir.path() / "s.srdf").string()), std::string::npos) << message;
  }
}

TEST(RobotErrors, MissingExplicitSrdf) {
  TempDir dir;
  const auto urdf =
      dir.write("s.urdf", arm(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)"));
  RobotLoadOptions options;
  options.srdf = dir.path() / "absent.srdf";
  const std::string message = loadError(urdf, options);
  EXPECT_NE(message.find("absent.srdf"), std::string::npos) << message;
}

TEST(RobotErrors, StructuralUrdfErrors) {
  TempDir dir;
  // Limits reversed.
  auto urdf =
      dir.write("rev.urdf", arm(R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)"));
  std::string message = loadError(urdf);
  EXPECT_NE(message.find("rev.urdf:2: joint 'hinge'"), std::string::npos) << message;
  // Mimic of an unknown joint.
  urdf = dir.write(
      "mimic.urdf",
      arm(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="ghost"/>)"));
  message = loadError(urdf);
  EXPECT_NE(message.find("mimic.urdf:2: joint 'hinge': mimics unknown joint 'ghost'"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace refinery
