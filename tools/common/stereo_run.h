// Tracks a simulated sequence with two cameras against ground truth (§8.2.1): the engine behind
// `chromocap evaluate --stereo` and the stereo end-to-end test. Each pair is tracked once by
// StereoTracker; its camera-1 view tracker is exactly the single-camera tracker, so one run
// measures one camera and two cameras on the same frames.
#pragma once

#include "chromocap/image.h"
#include "chromocap/stereo_tracker.h"
#include "sequence.h"
#include "sim/stereo_simulator.h"

#include <string>
#include <vector>

namespace chromocap::eval {

// Errors of one estimate against the truth in camera 1's frame.
struct StereoFrameErrors {
  float wristDepthMm = 0.0f;  // |z_est - z_true| of the wrist joint
  float wristMm = 0.0f;       // |wrist_est - wrist_true|, 3-D
  float jointMm = 0.0f;       // root-relative joint error (metrics.h)
};

// Means (and the median of the depth error) over the frames both answers found the glove in
// camera 1.
struct StereoErrorSummary {
  double wristDepthMm = 0.0, wristDepthMedianMm = 0.0, wristMm = 0.0, jointMm = 0.0;
};

struct StereoSequenceMetrics {
  std::string name;
  double offsetMs = 0.0;
  int frames = 0;
  int monoFound = 0;    // camera 1 alone found the glove
  int secondFound = 0;  // camera 2 alone found the glove
  int stereoFound = 0;  // the stereo tracker answered
  int compared = 0;     // frames in the summaries: camera 1 and the stereo answer both found
  StereoErrorSummary mono, stereo;
  double medianTrackMs = 0.0;  // StereoTracker::track per pair (both views + fusion + solve)
  double wristSpeedMm = 0.0;   // the true wrist's mean motion per frame (what an offset shifts)
};

struct StereoRunOptions {
  int pictureFrames = 0;  // frames shown in the picture (two views side by side), 0: none
  bool perFrame = false;  // one line per frame on stdout
};

struct StereoSequenceRun {
  StereoSequenceMetrics metrics;
  std::vector<StereoFrameErrors> mono, stereo;  // per compared frame
  RgbImage picture;  // rows of [camera 1 | camera 2] with both estimates overlaid
};

StereoFrameErrors stereoFrameErrors(const Joints3& estimate, const Joints3& truth);
StereoErrorSummary summariseStereoErrors(const std::vector<StereoFrameErrors>& frames);

class StereoSequenceRunner {
 public:
  StereoSequenceRunner(const HandModel& model, const Garment& garment);
  // Runs every frame of `sequence`, camera 2 `simulator.offsetSeconds()` later.
  StereoSequenceRun run(StereoTracker& tracker, sim::StereoFrameSimulator& simulator,
                        const poses::Sequence& sequence, const StereoRunOptions& options);

 private:
  const HandModel& model_;
  Garment garment_;
};

}  // namespace chromocap::eval
