#pragma once
// The benchmark harness: medians of repeated runs after a warm-up, with min
// and max (ARCHITECTURE.md, Conventions: timings). Tests never assert times.
#include <functional>
#include <vector>

namespace sb {

struct TimingStats {
  double medianMs = 0, minMs = 0, maxMs = 0;
  std::vector<double> samplesMs;
};

// Runs `fn` `warmup` times untimed, then `repeats` times timed.
TimingStats measure(const std::function<void()>& fn, int repeats = 5, int warmup = 1);

double median(std::vector<double> values);

// Peak resident set size of this process so far (VmHWM), in MiB.
double peakMemoryMb();

} // namespace sb
