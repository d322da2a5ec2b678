// Tracks a simulated sequence frame by frame against its ground truth: the engine behind
// `chromocap evaluate`, the appliance's synthetic mode and the end-to-end tests.
#pragma once

#include "hand_tile.h"
#include "metrics.h"
#include "overlay.h"
#include "sim_source.h"

#include "chromocap/status.h"
#include "chromocap/tracker.h"

#include <functional>
#include <ostream>
#include <vector>

namespace chromocap::eval {

// What the strip shows of each chosen frame.
enum class StripStyle {
  kHandCrops,   // hand_tile.h: truth | estimate | classified ids, cropped around the glove
  kWholeFrames  // the whole frame halved: truth above, estimate below
};

struct RunOptions {
  int stripTiles = 6;                 // frames shown in the picture (0: no picture)
  StripStyle stripStyle = StripStyle::kHandCrops;
  int panel = 200;                    // kHandCrops: side of each square panel, pixels
  std::ostream* perFrame = nullptr;   // one human-readable line per frame when set
  std::function<void(const TrackedPose&)> onPose;  // e.g. publish to the appliance's sinks
  // When set, called with every frame drawn with the estimate (the tracked hand in the glove's
  // colours, its skeleton, the true skeleton thin, a label), e.g. to write a video. The first
  // failure is kept in SequenceRun::overlayStatus and ends the calls.
  std::function<Status(const RgbImage&)> overlayFrame;
};

struct SequenceRun {
  SequenceMetrics metrics;
  std::vector<FrameRecord> records;
  std::vector<TrackedPose> poses;
  // kHandCrops: the tiles two to a row; kWholeFrames: frames with the true skeleton on top,
  // the estimated hand below.
  RgbImage strip;
  Status overlayStatus = Status::ok();
};

// A kHandCrops strip holds the tiles in frame order, kStripColumns to a row, kStripGap pixels
// apart (black between).
inline constexpr int kStripGap = 8;
inline constexpr int kStripColumns = 2;

class SequenceRunner {
 public:
  SequenceRunner(const HandModel& model, const Garment& garment, const CameraIntrinsics& camera);
  // Runs `source` to its end through `tracker`.
  SequenceRun run(Tracker& tracker, SimulatedFrameSource& source, const RunOptions& options);

 private:
  void addFrameTile(SequenceRun& run, int tile, const sim::SimulatedFrame& frame,
                    const TrackedPose& pose, float errorMm);
  RgbImage overlayFrame(const sim::SimulatedFrame& frame, const TrackedPose& pose, float errorMm);

  const HandModel& model_;
  Garment garment_;
  HandOverlay overlay_;
};

}  // namespace chromocap::eval
