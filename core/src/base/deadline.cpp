#include "refinery/deadline.h"

#include <cmath>

namespace refinery {

Deadline Deadline::in(double seconds) {
  if (!(seconds > 0.0) || std::isinf(seconds)) return never();
  // Clamp far-away deadlines so the addition cannot overflow the clock's range.
  const double capped = std::min(seconds, 1.0e9);
  return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(capped)));
}

double Deadline::remainingSeconds() const {
  if (isNever()) return std::numeric_limits<double>::infinity();
  const auto left = std::chrono::duration<double>(when_ - Clock::now()).count();
  return left > 0.0 ? left : 0.0;
}

Deadline Deadline::capped(double seconds) const {
  const Deadline other = in(seconds);
  return other.when_ < when_ ? other : *this;
}

}  // namespace refinery
