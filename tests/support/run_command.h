#pragma once
// Runs a command line and captures its exit code and output, for CLI tests.

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

namespace refinery::test {

struct CommandResult {
  int exit_code = -1;  ///< -1 when the process did not exit normally (signal)
  int signal = 0;      ///< the terminating signal, if any
  std::string output;  ///< stdout and stderr, interleaved
};

/// Runs `command` through /bin/sh with stderr folded into stdout.
inline CommandResult runCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

}  // namespace refinery::test
