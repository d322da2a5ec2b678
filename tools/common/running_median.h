// The median of the last N values, in fixed storage (no allocation): the live body mode's view-1
// lead follows the running median of the frame pairing's offsets, so a drifting offset between
// two free-running cameras (§6.1.2) is followed while one late frame's jitter is not.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace chromocap::eval {

template <std::size_t N>
class RunningMedian {
  static_assert(N > 0);

 public:
  void add(std::int64_t value) {
    window_[next_] = value;
    next_ = (next_ + 1) % N;
    count_ = std::min(count_ + 1, N);
  }
  // The median of the values in the window (the mean of the middle two for an even count); 0
  // before the first add().
  double median() const {
    if (count_ == 0) return 0.0;
    std::array<std::int64_t, N> sorted = window_;
    std::sort(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(count_));
    const std::size_t mid = count_ / 2;
    return count_ % 2 ? static_cast<double>(sorted[mid])
                      : 0.5 * (static_cast<double>(sorted[mid - 1]) + static_cast<double>(sorted[mid]));
  }
  std::size_t size() const { return count_; }
  void clear() { count_ = next_ = 0; }

 private:
  std::array<std::int64_t, N> window_{};
  std::size_t next_ = 0, count_ = 0;
};

}  // namespace chromocap::eval
