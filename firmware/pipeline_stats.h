// What the appliance measures per frame (issue 10 point 4): capture-to-report latency, frames
// captured, tracked and dropped, and the tracker's stage times, kept over a fixed window of
// recent frames so the numbers printed by `chromocapd --stats` are current, not lifetime means.
#pragma once

#include "chromocap/tracker.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace chromocap::firmware {

// The last kCapacity samples of a quantity (nanoseconds); percentiles by selection over a
// copy in scratch sized at compile time, so recording a sample never allocates.
class SampleWindow {
 public:
  static constexpr std::size_t kCapacity = 1024;
  void add(std::uint64_t ns);
  void clear() { count_ = next_ = 0; }
  std::size_t size() const { return count_; }
  // The p-quantile (0..1) of the samples in the window, nearest rank; 0 when empty.
  std::uint64_t percentile(double p) const;

 private:
  std::array<std::uint64_t, kCapacity> samples_{};
  mutable std::array<std::uint64_t, kCapacity> scratch_{};
  std::size_t count_ = 0, next_ = 0;
};

// One camera's frames (two-camera sessions count each camera apart).
struct CameraCounters {
  std::uint64_t captured = 0;    // frames its capture thread delivered
  std::uint64_t dropped = 0;     // replaced by a newer one of this camera before tracking
  std::uint64_t sourceGaps = 0;  // frames the source itself skipped (sequence-number gaps)
  std::uint64_t unpaired = 0;    // taken, but no frame of the other camera within the pairing offset
};

struct PipelineCounters {
  std::uint64_t captured = 0;    // frames the capture threads delivered (all cameras)
  std::uint64_t tracked = 0;     // frames (or frame pairs) the tracking thread tracked and reported
  std::uint64_t dropped = 0;     // captured but replaced by a newer one before tracking (all cameras)
  std::uint64_t sourceGaps = 0;  // frames the sources themselves skipped (sequence-number gaps)
  std::uint64_t lost = 0;        // tracked frames without the glove (hand 0) or the body
  std::uint64_t lostSecond = 0;  // two hands: tracked frames without hand 1
  int cameras = 1;
  std::array<CameraCounters, 2> camera{};
  std::uint64_t sinkDropped = 0; // poses a sink dropped by design (kErrAgain: a USB host not reading)
  std::uint64_t refused = 0;     // frames not tracked because the database changed under us
};

// One --stats line's worth, over the window since the previous snapshot.
struct PipelineSnapshot {
  PipelineCounters total;
  double seconds = 0;            // length of the window
  double fps = 0;                // tracked frames per second in the window
  std::uint64_t droppedInWindow = 0;
  std::uint64_t latencyP50 = 0, latencyP99 = 0, latencyMax = 0;  // ns, capture -> reported
  StageTimes medianStages;       // ns, camera 1's tracker stages (median of the window)
  std::uint64_t pairOffsetP50 = 0;  // ns, two cameras: |camera 2 - camera 1| of the pairs (median)
  std::size_t samples = 0;

  std::string describe() const;  // "30.0 fps, 0 dropped (0 total), latency p50 ..."
};

}  // namespace chromocap::firmware
