#include "paced_source.h"

#include <time.h>

namespace chromocap::firmware {

PacedSource::PacedSource(std::unique_ptr<FrameSource> inner, double fps, const Clock& clock)
    : inner_(std::move(inner)), periodNs_(static_cast<std::uint64_t>(1e9 / fps)), clock_(clock) {}

int PacedSource::next(Frame& out, int timeoutMs) {
  const int rc = inner_->next(out, timeoutMs);
  if (rc != 0) return rc;
  std::uint64_t now = clock_.nowNs();
  if (dueNs_ == 0) dueNs_ = now;
  if (now < dueNs_) {
    const timespec until{static_cast<time_t>(dueNs_ / 1'000'000'000ull),
                         static_cast<long>(dueNs_ % 1'000'000'000ull)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) != 0) {
    }
    now = clock_.nowNs();
  } else if (now > dueNs_ + periodNs_) {
    ++late_;
    dueNs_ = now;
  }
  out.timestampNs = now;
  dueNs_ += periodNs_;
  return 0;
}

}  // namespace chromocap::firmware
