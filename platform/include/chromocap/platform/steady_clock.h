// CLOCK_MONOTONIC as the core's Clock (the same clock V4L2 timestamps use).
#pragma once

#include "chromocap/io.h"

namespace chromocap::platform {

class SteadyClock final : public Clock {
 public:
  std::uint64_t nowNs() const override;
};

}  // namespace chromocap::platform
