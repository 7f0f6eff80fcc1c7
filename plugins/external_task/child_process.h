#pragma once
// Runs a program (no shell) with stdout/stderr redirected to files, killed when a
// deadline passes.

#include <filesystem>
#include <string>
#include <vector>

#include "refinery/deadline.h"

namespace refinery::external {

struct ChildOutcome {
  bool started = false;
  std::string start_error;  ///< why it could not start
  bool timed_out = false;   ///< killed at the deadline
  int exit_code = -1;       ///< when it exited normally
  int signal = 0;           ///< when a signal ended it
};

/// Starts argv[0] (searched in PATH when it has no '/') in its own process group, in
/// `work_dir`, and waits for it; at the deadline the whole group gets SIGKILL.
ChildOutcome runChild(const std::vector<std::string>& argv, const std::filesystem::path& work_dir,
                      const std::filesystem::path& stdout_file,
                      const std::filesystem::path& stderr_file, Deadline deadline);

}  // namespace refinery::external
