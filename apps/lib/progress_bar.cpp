#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace refinery::app {

namespace {
constexpr int kWidth = 24;
constexpr double kPlainIntervalS = 5.0;  // non-terminal output: one line per 5 s at most
}  // namespace

ProgressBar::ProgressBar(std::ostream& out, int total, bool interactive, bool quiet)
    : out_(out),
      total_(std::max(total, 1)),
      interactive_(interactive),
      quiet_(quiet),
      start_(std::chrono::steady_clock::now()),
      last_plain_(start_) {}

bool ProgressBar::isTerminal(std::FILE* stream) {
  return ::isatty(::fileno(stream)) != 0;
}

std::string ProgressBar::formatSeconds(double seconds) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  if (seconds < 10.0) {
    text.precision(1);
    text << seconds << "s";
  } else if (seconds < 60.0) {
    text << static_cast<int>(std::lround(seconds)) << "s";
  } else {
    const long total = std::lround(seconds);
    text << total / 60 << "m" << (total % 60 < 10 ? "0" : "") << total % 60 << "s";
  }
  return text.str();
}

void ProgressBar::update(int done, const std::string& status) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const bool complete = done >= total_;
  if (!interactive_ && !complete && last_plain_done_ >= 0 &&
      std::chrono::duration<double>(now - last_plain_).count() < kPlainIntervalS) {
    return;
  }
  std::ostringstream line;
  const int filled = std::clamp(done * kWidth / total_, 0, kWidth);
  line << "[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << done
       << "/" << total_;
  if (!status.empty()) line << " \xc2\xb7 " << status;
  if (done > 0 && !complete) {
    line << " \xc2\xb7 ETA " << formatSeconds(elapsed / done * (total_ - done));
  } else if (complete) {
    line << " \xc2\xb7 " << formatSeconds(elapsed);
  }
  if (interactive_) {
    // Pad so that a shorter line fully covers the previous one.
    std::string text = line.str();
    if (text.size() < 100) text += std::string(100 - text.size(), ' ');
    out_ << "\r" << text << std::flush;
    open_line_ = true;
  } else {
    out_ << line.str() << "\n" << std::flush;
    last_plain_ = now;
    last_plain_done_ = done;
  }
}

void ProgressBar::finish() {
  if (open_line_) out_ << "\n" << std::flush;
  open_line_ = false;
}

}  // namespace refinery::app
