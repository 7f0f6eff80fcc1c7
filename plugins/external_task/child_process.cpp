#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <thread>

extern char** environ;

namespace refinery::external {

ChildOutcome runChild(const std::vector<std::string>& argv, const std::filesystem::path& work_dir,
                      const std::filesystem::path& stdout_file,
                      const std::filesystem::path& stderr_file, Deadline deadline) {
  ChildOutcome outcome;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Its own process group, so that a timeout also ends what the planner started.
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);

  // Run in the temporary folder, so that planners which write extra files (e.g.
  // Fast Downward's output.sas) leave them there (posix_spawn_file_actions_addchdir_np,
  // glibc >= 2.29); every path handed to the child is absolute anyway.
  posix_spawn_file_actions_addchdir_np(&actions, work_dir.c_str());
  pid_t pid = 0;
  const bool search_path = argv.front().find('/') == std::string::npos;
  const int rc = search_path
                     ? posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ)
                     : posix_spawn(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (rc != 0) {
    outcome.start_error = std::strerror(rc);
    return outcome;
  }
  outcome.started = true;

  int status = 0;
  auto pause = std::chrono::milliseconds(1);
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      outcome.start_error = std::strerror(errno);
      return outcome;
    }
    if (deadline.expired()) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      outcome.timed_out = true;
      return outcome;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
  // Whatever the planner left running in its group goes too.
  ::kill(-pid, SIGKILL);
  return outcome;
}

}  // namespace refinery::external
