#include "evaluation/benchmark.h"

#include <algorithm>
#include <fstream>
#include <string>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"

namespace sb {

double median(std::vector<double> v) {
  if (v.empty()) throw Error(ErrorCode::InvalidArgument, "median of no values");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TimingStats measure(const std::function<void()>& fn, int repeats, int warmup) {
  if (repeats < 1) throw Error(ErrorCode::InvalidArgument, "a measurement needs at least one run");
  for (int i = 0; i < warmup; ++i) fn();
  TimingStats s;
  for (int i = 0; i < repeats; ++i) {
    Timer t;
    fn();
    s.samplesMs.push_back(t.milliseconds());
  }
  s.medianMs = median(s.samplesMs);
  s.minMs = *std::min_element(s.samplesMs.begin(), s.samplesMs.end());
  s.maxMs = *std::max_element(s.samplesMs.begin(), s.samplesMs.end());
  return s;
}

double peakMemoryMb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    std::getline(in, key);
  }
  return 0;
}

} // namespace sb
