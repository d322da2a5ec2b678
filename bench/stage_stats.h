// What the per-stage frame benchmarks (tracker_frame, body_stages) share: the thread's CPU
// clock and the percentile of a set of samples.
#pragma once

#include "chromocap/io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <vector>

namespace chromocap::bench {

// The tracking thread's CPU time: on a shared machine, wall time also counts the slices other
// processes run on the same core; this clock does not.
class ThreadCpuClock final : public Clock {
 public:
  std::uint64_t nowNs() const override {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<std::uint64_t>(t.tv_sec) * 1000000000u + static_cast<std::uint64_t>(t.tv_nsec);
  }
};

// The value at fraction p of the sorted samples (nearest rank: p = 0.5 the median, 0.9 the p90).
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  const std::size_t i = std::clamp<std::size_t>(rank, 1, v.size()) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

}  // namespace chromocap::bench
