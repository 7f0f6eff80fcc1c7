// Bad scene files: every error is a ConfigError naming file:line and what is wrong.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "refinery/error.h"
#include "refinery/scene.h"
#include "robot/temp_files.h"

namespace refinery {
namespace {

struct BadScene {
  std::string label;
  std::string yaml;
  std::vector<std::string> expected;  ///< substrings of the message
};

void PrintTo(const BadScene& s, std::ostream* os) {
  *os << s.label;
}

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

const char* kTable = "tables:\n  - {name: table, position: [1, 0]}\n";

TEST_P(SceneErrors, AreLocatedConfigErrors) {
  test::TempDir dir;
  const auto file = dir.write("bad.yaml", GetParam().yaml);
  try {
    Scene::load(file);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
    for (const auto& part : GetParam().expected)
      EXPECT_NE(message.find(part), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, SceneErrors,
    ::testing::Values(
        BadScene{"unknown_top_key",
                 "tables: []\nobstacels: []\n",
                 {"bad.yaml:2:1", "unknown key 'obstacels'", "obstacles", "regions", "robot"}},
        BadScene{"unknown_object_key",
                 std::string(kTable) + "objects:\n  - name: c\n    shape: {type: sphere, radius: "
                                       "0.1}\n    position: [0, 0, 1]\n"
                                       "    colour: red\n",
                 {"bad.yaml:7:5", "objects[0]", "unknown key 'colour'", "valid keys:", "position"}},
        BadScene{
            "unknown_shape_key",
            "objects:\n  - name: c\n    shape: {type: cylinder, radius: 0.1, height: 0.2, length: "
            "3}\n"
            "    position: [0, 0, 1]\n",
            {"bad.yaml:3:", "objects[0].shape", "unknown key 'length'", "height, radius, type"}},
        BadScene{"unknown_shape_type",
                 "objects:\n  - name: c\n    shape: {type: cone, radius: 0.1}\n    position: [0, "
                 "0, 1]\n",
                 {"bad.yaml:3:", "unknown value 'cone'", "box, cylinder, sphere, mesh"}},
        BadScene{"negative_radius",
                 "objects:\n  - name: c\n    shape: {type: cylinder, radius: -0.05, height: 0.25}\n"
                 "    position: [0, 0, 1]\n",
                 {"bad.yaml:3:", "radius", "> 0"}},
        BadScene{"nan_box_size",
                 "objects:\n  - name: c\n    shape: {type: box, size: [0.1, .nan, 0.1]}\n    "
                 "position: [0, 0, 1]\n",
                 {"bad.yaml:3:", "size", "finite"}},
        BadScene{"negative_table_thickness",
                 "tables:\n  - {name: t, position: [0, 0], thickness: -0.2}\n",
                 {"bad.yaml:2:", "tables[0].thickness", "> 0"}},
        BadScene{"duplicate_name",
                 std::string(kTable) + "objects:\n  - {name: table, shape: {type: sphere, radius: "
                                       "0.1}, position: [0, 0, 1]}\n",
                 {"bad.yaml:4:", "duplicate name 'table'"}},
        BadScene{"duplicate_region_name",
                 std::string(kTable) +
                     "objects:\n  - {name: can, shape: {type: sphere, radius: 0.1}, on: table, "
                     "position: [1, 0]}\n"
                     "regions:\n  - {name: can, on: table, position: [1, 0], size: [0.1, 0.1]}\n",
                 {"bad.yaml:6:", "duplicate name 'can'"}},
        BadScene{"on_is_not_a_table",
                 "objects:\n  - {name: c, shape: {type: sphere, radius: 0.1}, on: shelf, position: "
                 "[1, 0]}\n",
                 {"bad.yaml:2:", "'shelf' is not a table"}},
        BadScene{"position_size_with_on",
                 std::string(kTable) + "objects:\n  - {name: c, shape: {type: sphere, radius: "
                                       "0.1}, on: table, position: [1, 0, 1]}\n",
                 {"bad.yaml:4:", "position", "2 numbers"}},
        BadScene{"tilted_on_table",
                 std::string(kTable) + "objects:\n  - {name: c, shape: {type: sphere, radius: "
                                       "0.1}, on: table, position: [1, 0], "
                                       "rpy: [0.5, 0, 0]}\n",
                 {"bad.yaml:4:", "upright"}},
        BadScene{"missing_mesh_file",
                 "objects:\n  - {name: m, shape: {type: mesh, file: nowhere.stl}, position: [0, 0, "
                 "1]}\n",
                 {"bad.yaml:2:", "nowhere.stl"}},
        BadScene{"region_color_out_of_range",
                 std::string(kTable) +
                     "regions:\n  - {name: r, on: table, position: [1, 0], size: [0.1, 0.1], "
                     "color: [2, 0, 0]}\n",
                 {"bad.yaml:4:", "color", "[0, 1]"}},
        BadScene{"unknown_robot_key",
                 "robot: {base: [0, 0, 0], torse: 0.3}\n",
                 {"bad.yaml:1:", "robot", "unknown key 'torse'", "torso"}},
        BadScene{"robot_base_size",
                 "robot: {base: [0, 0]}\n",
                 {"bad.yaml:1:", "robot.base", "3 numbers"}},
        BadScene{"not_a_mapping", "- just\n- a list\n", {"bad.yaml:1:", "mapping"}}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return info.param.label; });

}  // namespace
}  // namespace refinery
