// Two unsynchronised cameras as one stereo source. The thesis' two webcams are free-running
// and their frames can be up to 30 ms apart (§6.1.2); pairing takes, for each frame of one
// camera, the other camera's frame nearest in time, and reports how far apart they were.
#pragma once

#include "chromocap/io.h"

#include <cstdint>
#include <memory>
#include <string>

namespace chromocap::platform {

// The pairing rule on timestamps alone (testable without cameras). Given the oldest unpaired
// frame of each camera: if they are within maxOffsetNs they pair; otherwise the older one can
// never find a closer partner (the other camera's frames only get later) and is dropped.
class TimestampPairer {
 public:
  enum class Decision { Pair, DropA, DropB };
  explicit TimestampPairer(std::uint64_t maxOffsetNs) : maxOffsetNs_(maxOffsetNs) {}
  Decision decide(std::uint64_t tA, std::uint64_t tB) const;
  std::uint64_t maxOffsetNs() const { return maxOffsetNs_; }

 private:
  std::uint64_t maxOffsetNs_;
};

struct FramePair {
  Frame a, b;              // views valid until the next nextPair()
  std::int64_t offsetNs = 0;  // b.timestampNs - a.timestampNs
};

class PairingSource {
 public:
  PairingSource(std::unique_ptr<FrameSource> a, std::unique_ptr<FrameSource> b,
                std::uint64_t maxOffsetNs = 30'000'000);

  // Waits up to timeoutMs in each camera. Returns 0 with a pair, or the first camera error
  // (kErrAgain, kErrNoDevice, kErrEndOfStream...), lastError() naming the camera.
  int nextPair(FramePair& out, int timeoutMs);
  std::string lastError() const { return error_; }

  std::uint64_t pairs() const { return pairs_; }
  std::uint64_t droppedA() const { return droppedA_; }
  std::uint64_t droppedB() const { return droppedB_; }
  std::int64_t lastOffsetNs() const { return lastOffsetNs_; }

 private:
  int fill(int which, int timeoutMs);

  std::unique_ptr<FrameSource> sources_[2];
  Frame pending_[2];
  bool have_[2] = {false, false};
  TimestampPairer pairer_;
  std::uint64_t pairs_ = 0, droppedA_ = 0, droppedB_ = 0;
  std::int64_t lastOffsetNs_ = 0;
  std::string error_;
};

}  // namespace chromocap::platform
