#include "chromocap/platform/steady_clock.h"

#include <time.h>

namespace chromocap::platform {

std::uint64_t SteadyClock::nowNs() const {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}

}  // namespace chromocap::platform
