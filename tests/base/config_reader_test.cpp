#include <gtest/gtest.h>

#include "refinery/config.h"

namespace refinery {
namespace {

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigReader, ReadsValuesAndDefaults) {
  ConfigReader reader(YAML::Load("a: 1.5\nb: text\nc: [x, y]\nd: true\n"), "f.yaml", "");
  EXPECT_EQ(reader.get<double>("a", 0.0), 1.5);
  EXPECT_EQ(reader.get<std::string>("b", ""), "text");
  EXPECT_EQ(reader.get<std::vector<std::string>>("c", {}), (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(reader.get<bool>("d", false));
  EXPECT_EQ(reader.get<int>("missing", 7), 7);
  EXPECT_NO_THROW(reader.finish());
}

TEST(ConfigReader, UnknownKeyNamesFileLineColumnPathAndValidKeys) {
  ConfigReader reader(YAML::Load("alpha: 1\n  \nbeta: 2\n"), "run.yaml", "plugins.x");
  reader.get<int>("alpha", 0);
  reader.allow("gamma");
  const std::string message = errorOf([&] { reader.finish(); });
  EXPECT_EQ(message, "run.yaml:3:1: plugins.x: unknown key 'beta' (valid keys: alpha, gamma)");
}

TEST(ConfigReader, KeysThatAreNotNamesAreLocatedErrors) {
  // YAML allows lists and mappings as keys; a reader must refuse them, not let yaml-cpp's
  // conversion error escape (found by fuzz_scene).
  ConfigReader reader(YAML::Load("alpha: 1\n[0.8, -0.3]: 2\n"), "run.yaml", "tables[0]");
  reader.get<int>("alpha", 0);
  EXPECT_EQ(errorOf([&] { reader.finish(); }),
            "run.yaml:2:1: tables[0]: expected a key name, got a list");
  const YAML::Node root = YAML::Load("{a: 1}: x\nb: y\n");
  ConfigReader keys(root, "run.yaml", "");
  auto it = root.begin();
  EXPECT_EQ(errorOf([&] { keys.keyText(it->first); }),
            "run.yaml:1:1: expected a key name, got a mapping");
  ++it;
  EXPECT_EQ(keys.keyText(it->first), "b");
}

TEST(ConfigReader, WrongTypeNamesTheKeyAndValue) {
  ConfigReader reader(YAML::Load("steps: many\n"), "run.yaml", "training");
  const std::string message = errorOf([&] { reader.get<int>("steps", 1); });
  EXPECT_EQ(message, "run.yaml:1:8: training.steps: expected an integer, got 'many'");
}

TEST(ConfigReader, MissingRequiredKey) {
  ConfigReader reader(YAML::Load("a: 1\n"), "run.yaml", "plugins.task_planner");
  const std::string message = errorOf([&] { reader.require<std::string>("plugin"); });
  EXPECT_NE(message.find("run.yaml:1:1: plugins.task_planner: missing required key 'plugin'"),
            std::string::npos)
      << message;
}

TEST(ConfigReader, RangeChecks) {
  ConfigReader reader(YAML::Load("p: -1\nn: 500\nc: fast\nz: .nan\n"), "r.yaml", "");
  EXPECT_NE(errorOf([&] {
              reader.getPositive("p", 1.0);
            }).find("r.yaml:1:4: p: must be a finite number > 0"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { reader.getInt("n", 1, 1, 100); }).find("must be an integer in [1, 100]"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              reader.getChoice("c", "a", {"a", "b"});
            }).find("unknown value 'fast' (valid: a, b)"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { reader.getPositive("z", 1.0); }).find("must be a finite number"),
            std::string::npos);
}

TEST(ConfigReader, NonMappingIsRefused) {
  EXPECT_NE(errorOf([] {
              ConfigReader(YAML::Load("[1, 2]"), "r.yaml", "plugins");
            }).find("plugins: expected a mapping"),
            std::string::npos);
}

TEST(ConfigReader, NullReadsAsEmptyMapping) {
  ConfigReader reader(YAML::Node(), "r.yaml", "");
  EXPECT_EQ(reader.get<int>("a", 3), 3);
  EXPECT_NO_THROW(reader.finish());
}

TEST(ConfigReader, RelativePathsResolveAgainstTheBase) {
  ConfigReader reader(YAML::Load("rel: ../models/r.urdf\nabs: /tmp/x\n"), "r.yaml", "");
  EXPECT_EQ(reader.getPath("rel", "/a/b/configs"), std::filesystem::path("/a/b/models/r.urdf"));
  EXPECT_EQ(reader.getPath("abs", "/a/b"), std::filesystem::path("/tmp/x"));
  EXPECT_TRUE(reader.getPath("none", "/a").empty());
  EXPECT_NE(
      errorOf([&] { reader.getPath("none", "/a", true); }).find("missing required key 'none'"),
      std::string::npos);
}

TEST(LoadYamlFile, MissingAndMalformedFiles) {
  EXPECT_NE(errorOf([] {
              loadYamlFile("/nonexistent/file.yaml");
            }).find("/nonexistent/file.yaml: cannot read"),
            std::string::npos);
}

}  // namespace
}  // namespace refinery
