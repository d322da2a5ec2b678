// Delivers another source's frames in real time, as a camera would (issue 10 point 4): frame n
// is released at start + n / fps and stamped with the CLOCK_MONOTONIC time of its release, so
// capture -> report latency can be measured on recordings and on the synthetic sequence. A
// frame the inner source produced late is released at once and the schedule restarts from
// it (a camera that falls behind does not deliver a burst to catch up).
#pragma once

#include "chromocap/io.h"

#include <cstdint>
#include <memory>

namespace chromocap::firmware {

class PacedSource final : public FrameSource {
 public:
  PacedSource(std::unique_ptr<FrameSource> inner, double fps, const Clock& clock);

  int next(Frame& out, int timeoutMs) override;
  std::string name() const override { return inner_->name(); }
  std::string lastError() const override { return inner_->lastError(); }

  std::uint64_t late() const { return late_; }  // frames the inner source delivered too late

 private:
  std::unique_ptr<FrameSource> inner_;
  std::uint64_t periodNs_;
  const Clock& clock_;
  std::uint64_t dueNs_ = 0;
  std::uint64_t late_ = 0;
};

}  // namespace chromocap::firmware
