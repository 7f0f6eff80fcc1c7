#pragma once
// Helpers shared by the test suites.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace refinery::test {

/// The source tree (for examples/ and tests/ data files).
inline std::filesystem::path sourceDir() {
  return REFINERY_SOURCE_DIR;
}
/// The build tree.
inline std::filesystem::path binaryDir() {
  return REFINERY_BINARY_DIR;
}
/// The refinery executable under test.
inline std::filesystem::path cliPath() {
  return REFINERY_CLI;
}

/// ../shared/data as named by REFINERY_SHARED_DATA, or empty when it is not set or missing.
inline std::filesystem::path sharedDataDir() {
  const char* value = std::getenv("REFINERY_SHARED_DATA");
  if (value == nullptr || *value == '\0') return {};
  std::filesystem::path dir(value);
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path();
}

/// The whole content of a file ("" when it cannot be read).
inline std::string readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// The lines of `text`, without their line ends.
inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// A fresh, empty folder for one test: <tmp>/refinery-<suite>-<pid>-<name>.
inline std::filesystem::path scratchDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("refinery-" + suite + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace refinery::test

/// Skips the current test, with a message, when the shared test data is absent.
#define REFINERY_REQUIRE_SHARED_DATA()                                                      \
  do {                                                                                      \
    if (::refinery::test::sharedDataDir().empty())                                          \
      GTEST_SKIP() << "REFINERY_SHARED_DATA is not set (point it at ../shared/data to run " \
                      "the tests on real robots and IPC benchmarks)";                       \
  } while (0)
