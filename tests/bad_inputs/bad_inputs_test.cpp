// The bad-input corpus (tests/bad_inputs/cases.yaml): every case runs through the refinery
// executable and must end with exit code 2 and exactly one line of output, "refinery: error:
// ...", that matches the case's regex (which names the file and the line, key or element at
// fault). No signal, no sanitizer report, no "internal error".
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string name;
  std::string args;                        ///< after `refinery`, with {dir} and {plugins}
  std::map<std::string, std::string> env;  ///< extra environment, same placeholders
  std::string error;                       ///< ECMAScript regex the error line must match
};

void PrintTo(const BadInput& c, std::ostream* os) {
  *os << c.name;
}

fs::path corpusDir() {
  return test::sourceDir() / "tests/bad_inputs";
}

std::string substitute(std::string text) {
  const std::map<std::string, std::string> values = {{"{dir}", corpusDir().string()},
                                                     {"{plugins}", TEST_PLUGIN_ROOT}};
  for (const auto& [key, value] : values) {
    for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  }
  return text;
}

/// The cases of the manifest; a broken manifest is reported as one failing case.
std::vector<BadInput> loadCases() {
  std::vector<BadInput> cases;
  try {
    const YAML::Node root = YAML::LoadFile((corpusDir() / "cases.yaml").string());
    for (const auto& node : root["cases"]) {
      BadInput c;
      c.name = node["name"].as<std::string>();
      c.args = node["args"].as<std::string>();
      c.error = node["error"].as<std::string>();
      if (node["env"]) {
        for (const auto& kv : node["env"])
          c.env[kv.first.as<std::string>()] = kv.second.as<std::string>();
      }
      cases.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    cases.push_back({"manifest_is_readable", "", {}, std::string("cases.yaml: ") + e.what()});
  }
  return cases;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ExitTwoWithOneLocatedErrorLine) {
  const BadInput& c = GetParam();
  ASSERT_FALSE(c.args.empty()) << c.error;
  std::string command = "cd '" + corpusDir().string() + "' && env";
  // The corpus must not depend on the caller's plugin path unless a case sets one.
  if (c.env.count("REFINERY_PLUGIN_PATH") == 0) command += " -u REFINERY_PLUGIN_PATH";
  for (const auto& [key, value] : c.env) command += " " + key + "='" + substitute(value) + "'";
  command += " '" + test::cliPath().string() + "' " + substitute(c.args);

  const test::CommandResult result = test::runCommand(command);
  SCOPED_TRACE(command);
  EXPECT_EQ(result.signal, 0) << result.output;
  EXPECT_EQ(result.exit_code, 2) << result.output;
  for (const char* report : {"AddressSanitizer", "LeakSanitizer", "runtime error:",
                             "UndefinedBehaviorSanitizer", "internal error", "terminate called"}) {
    EXPECT_EQ(result.output.find(report), std::string::npos) << report << "\n" << result.output;
  }
  const auto out = lines(result.output);
  ASSERT_EQ(out.size(), 1u) << "expected exactly one line of output:\n" << result.output;
  EXPECT_EQ(out[0].rfind("refinery: error: ", 0), 0u) << out[0];
  EXPECT_TRUE(std::regex_search(out[0], std::regex(c.error)))
      << "the error line\n  " << out[0] << "\ndoes not match\n  " << c.error;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputs, ::testing::ValuesIn(loadCases()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace refinery
