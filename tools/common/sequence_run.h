// Tracks a simulated sequence frame by frame against its ground truth: the engine behind
// `chromocap evaluate`, the appliance's synthetic mode and the end-to-end tests.
#pragma once

#include "metrics.h"
#include "overlay.h"
#include "sim_source.h"

#include "chromocap/tracker.h"

#include <functional>
#include <ostream>
#include <vector>

namespace chromocap::eval {

struct RunOptions {
  int stripTiles = 6;                 // frames shown in the picture (0: no picture)
  std::ostream* perFrame = nullptr;   // one human-readable line per frame when set
  std::function<void(const TrackedPose&)> onPose;  // e.g. publish to the appliance's sinks
};

struct SequenceRun {
  SequenceMetrics metrics;
  std::vector<FrameRecord> records;
  std::vector<TrackedPose> poses;
  RgbImage strip;  // top row: frame + ground-truth skeleton; bottom: estimated hand + skeleton
};

class SequenceRunner {
 public:
  SequenceRunner(const HandModel& model, const Garment& garment, const CameraIntrinsics& camera);
  // Runs `source` to its end through `tracker`.
  SequenceRun run(Tracker& tracker, SimulatedFrameSource& source, const RunOptions& options);

 private:
  void addTile(SequenceRun& run, int tile, const sim::SimulatedFrame& frame,
               const TrackedPose& pose, float errorMm);

  const HandModel& model_;
  Garment garment_;
  HandOverlay overlay_;
};

}  // namespace chromocap::eval
