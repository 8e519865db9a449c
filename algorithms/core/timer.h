#pragma once
// A monotonic stopwatch (std::chrono::steady_clock): never goes backwards when
// the wall clock is adjusted, so it is the only clock used for timings.
#include <chrono>

namespace sb {

class Timer {
public:
  Timer() : start_(Clock::now()) {}
  void restart() { start_ = Clock::now(); }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double milliseconds() const { return seconds() * 1e3; }

private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

} // namespace sb
