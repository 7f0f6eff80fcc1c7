#pragma once
// A progress bar for long subcommands (train, bench): "[#####.....] 7/20 · <status> ·
// ETA 12s". On a terminal it redraws one line with \r; otherwise (a log file, a pipe) it
// prints a plain line now and then, so logs stay readable.

#include <chrono>
#include <cstdio>
#include <ostream>
#include <string>

namespace refinery::app {

class ProgressBar {
 public:
  /// `interactive`: redraw in place (stream is a terminal); see isTerminal().
  ProgressBar(std::ostream& out, int total, bool interactive, bool quiet = false);
  /// Draws `done` of the total with a short status text (e.g. "mean reward 12.5").
  void update(int done, const std::string& status);
  /// Ends the bar's line (on a terminal); safe to call twice.
  void finish();

  /// Whether `stream` (stdout or stderr) is a terminal.
  static bool isTerminal(std::FILE* stream);
  /// "1m05s", "42s", "0.8s".
  static std::string formatSeconds(double seconds);

 private:
  std::ostream& out_;
  int total_;
  bool interactive_;
  bool quiet_;
  bool open_line_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_plain_;
  int last_plain_done_ = -1;
};

}  // namespace refinery::app
