// Latest-frame-wins hand-over from the capture thread to the tracking thread (issue 10 point 4).
//
// The core's Frame is a view that is valid only until the source's next next() (a V4L2 buffer
// is re-queued to the driver then), so the capture thread cannot hand the view itself to the
// tracker without waiting for it, which would serialise the two threads again. Instead it
// copies each frame into one of three buffers it owns in turn ("triple buffering"):
//   - the capture side fills its back buffer, then swaps it with the middle one;
//   - the tracking side swaps the middle buffer with the one it last tracked.
// Only indices move under the lock; no buffer is ever shared by both threads. A frame still
// in the middle when the next one is published was never tracked: it is replaced (counted as
// dropped), never queued, so the tracker always gets the newest frame and memory stays at
// three frames. Buffers are sized on the first frame (and again only if the size changes).
#pragma once

#include "chromocap/image.h"
#include "chromocap/io.h"

#include <array>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace chromocap::firmware {

struct CapturedFrame {
  RgbImage image;
  std::uint64_t sequence = 0;     // the source's sequence number
  std::uint64_t timestampNs = 0;  // the source's timestamp, as delivered
  std::uint64_t captureNs = 0;    // CLOCK_MONOTONIC capture time the latency is measured from

  Frame view() const { return Frame{image.view(), sequence, timestampNs}; }
};

class LatestFrameExchange {
 public:
  // Capture side. Copies `frame` and makes it the newest; true when it replaced a frame the
  // tracker had not taken (a drop).
  bool publish(const Frame& frame, std::uint64_t captureNs);
  // Tracking side. Waits up to timeoutMs for a frame newer than the last one taken; nullptr
  // on timeout or after close(). The frame stays valid until the next take().
  const CapturedFrame* take(int timeoutMs);
  // Wakes a waiting take(); later ones return an untaken frame, else nullptr at once.
  void close();
  void reopen();

  std::uint64_t published() const;
  std::uint64_t dropped() const;

 private:
  std::array<CapturedFrame, 3> slots_;
  int back_ = 0, middle_ = 1, front_ = 2;  // capture's, the hand-over's, the tracker's
  bool fresh_ = false;                     // the middle slot holds an untaken frame
  bool closed_ = false;
  std::uint64_t published_ = 0, dropped_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
};

}  // namespace chromocap::firmware
