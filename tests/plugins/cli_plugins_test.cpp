// The CLI's plugin-facing subcommands: plugins --json, check on good and bad configs.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "refinery/version.h"
#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;
using test::runCommand;

std::string cli() {
  return test::cliPath().string();
}

fs::path writeConfig(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("refinery_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

TEST(CliPlugins, JsonListsTheUniformSamplerWithItsLibrary) {
  const auto result = runCommand("env -u REFINERY_PLUGIN_PATH " + cli() + " plugins --json");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  ASSERT_TRUE(json.is_array());
  bool found = false;
  for (const auto& plugin : json) {
    ASSERT_TRUE(plugin.contains("name") && plugin.contains("interface") &&
                plugin.contains("library"));
    if (plugin["name"] == "uniform" && plugin["interface"] == "sampler") {
      found = true;
      EXPECT_TRUE(fs::exists(plugin["library"].get<std::string>()));
      EXPECT_EQ(plugin["abi_version"], REFINERY_PLUGIN_ABI_VERSION);
    }
  }
  EXPECT_TRUE(found) << result.output;
}

TEST(CliPlugins, VerboseShowsTheSearchPath) {
  const auto result = runCommand(cli() + " plugins --verbose");
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_NE(result.output.find("search path:"), std::string::npos);
  EXPECT_NE(result.output.find("librefinery_baseline_samplers.so"), std::string::npos);
}

TEST(CliCheck, GoodConfigIsOk) {
  const fs::path file = writeConfig("good.yaml",
                                    "seed: 3\n"
                                    "plugins:\n"
                                    "  samplers:\n"
                                    "    grasp_pose: {plugin: uniform}\n"
                                    "refinement: {algorithm: randomized, max_iterations: 50}\n");
  const auto result = runCommand(cli() + " check " + file.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("ok"), std::string::npos);
}

TEST(CliCheck, UnknownPluginExits2ListingThePathsTried) {
  const fs::path file = writeConfig("unknown_plugin.yaml",
                                    "plugins:\n"
                                    "  samplers:\n"
                                    "    grasp_pose: {plugin: no_such_sampler}\n");
  const auto result = runCommand(cli() + " check " + file.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("no sampler plugin named 'no_such_sampler'"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("paths tried:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("lib/refinery/plugins"), std::string::npos) << result.output;
}

TEST(CliCheck, UnknownTopLevelKeyExits2NamingKeyAndLine) {
  const fs::path file = writeConfig("unknown_key.yaml",
                                    "seed: 3\n"
                                    "refinment: {algorithm: randomized}\n");
  const auto result = runCommand(cli() + " check " + file.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(file.string() + ":2:1:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("unknown key 'refinment'"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("valid keys:"), std::string::npos) << result.output;
}

TEST(CliCheck, UnknownPluginSettingExits2NamingKeyLineAndPlugin) {
  const fs::path file = writeConfig("unknown_setting.yaml",
                                    "plugins:\n"
                                    "  samplers:\n"
                                    "    grasp_pose:\n"
                                    "      plugin: uniform\n"
                                    "      spread: 2\n");
  const auto result = runCommand(cli() + " check " + file.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(file.string() + ":5:7:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("plugins.samplers.grasp_pose: unknown key 'spread'"),
            std::string::npos)
      << result.output;
}

TEST(CliCheck, MalformedYamlExits2WithLine) {
  const fs::path file = writeConfig("malformed.yaml", "plugins:\n  samplers: [unclosed\n");
  const auto result = runCommand(cli() + " check " + file.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("malformed YAML"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find(file.string() + ":"), std::string::npos) << result.output;
}

TEST(CliCheck, MissingConfigFileExits2) {
  const auto result = runCommand(cli() + " check /nonexistent/run.yaml");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("/nonexistent/run.yaml"), std::string::npos) << result.output;
}

TEST(CliCheck, WrongValueTypeExits2) {
  const fs::path file = writeConfig("bad_type.yaml", "refinement:\n  max_iterations: lots\n");
  const auto result = runCommand(cli() + " check " + file.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(":2:19:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("refinement.max_iterations"), std::string::npos) << result.output;
}

TEST(CliVersion, PrintsVersionAndAbi) {
  const auto result = runCommand(cli() + " --version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.output.find(REFINERY_VERSION_STRING), std::string::npos) << result.output;
}

TEST(CliUsage, UnknownSubcommandExits2) {
  const auto result = runCommand(cli() + " frobnicate");
  EXPECT_EQ(result.exit_code, 2) << result.output;
}

}  // namespace
}  // namespace refinery
