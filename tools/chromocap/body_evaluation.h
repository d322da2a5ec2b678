// The §6.3 measures of the upper-body tracker on simulated two-camera sequences: RMS joint
// error (stage frame, mm) over sequences with occlusion (reach) and fast motion (jumping
// jacks), for several tracker configurations (prior and white balance on or off) on the very
// same frames, and the per-frame tracking time of two 640x480 views.
#pragma once

#include "chromocap/body_model.h"
#include "chromocap/body_tracker.h"
#include "chromocap/colour_model.h"
#include "chromocap/database.h"
#include "chromocap/garment.h"
#include "chromocap/status.h"
#include "sim/body_simulator.h"

#include <functional>
#include <string>
#include <vector>

namespace chromocap::bodyeval {

struct NamedConfig {
  std::string name;  // "prior+wb", "no prior, no wb", ...
  BodyTrackerConfig config;
};
// §6.3's comparison: ours (prior and white balance) against neither.
std::vector<NamedConfig> priorComparison();

struct FrameRecord {
  int frame = 0;
  double seconds = 0;
  bool found = false;
  double errorMm = 0;       // RMS over the joints, this frame
  double priorErrorMm = 0;  // the same for the fused lookup estimate (before the IK)
  double trackMs = 0;       // BodyTracker::track, both views, thread CPU time
  BodyTrackResult result;
};

struct ConfigScore {
  std::string config;
  int frames = 0, found = 0;
  double rmsJointMm = 0;    // over found frames and all joints
  double rmsPriorMm = 0;    // the fused lookup estimate's, likewise
  double medianMs = 0, p90Ms = 0;
};

struct SequenceScore {
  std::string sequence;
  std::vector<ConfigScore> configs;  // in the order given
};

struct EvaluationOptions {
  std::vector<std::string> sequences{"reach", "jumping-jacks"};
  int frames = 0;            // 0: each sequence's length
  bool lamp = true;          // §6.3's mixed light (white balance matters)
  double view1DelaySeconds = 0.0;
  bool modelDelay = true;    // tell the trackers the delay (BodyTrackerConfig::view1Lead)
  std::uint64_t seed = 1;
};

// Called per frame and configuration (for JSON lines, overlays).
using FrameCallback = std::function<void(const std::string& sequence, const std::string& config,
                                         const sim::BodyFrame& frame, const FrameRecord& record)>;

Result<std::vector<SequenceScore>> evaluate(const BodyModel& model, const Garment& garment,
                                            const ColourModel& colours, const DatabaseView& database,
                                            const std::vector<NamedConfig>& configs,
                                            const EvaluationOptions& options, const FrameCallback& onFrame = {});

// Over all sequences: RMS of the per-frame joint errors, weighting frames equally.
double overallRms(const std::vector<SequenceScore>& scores, std::size_t config);

// One JSON line: frame, time, found, the 10 joints in mm (stage frame) and both views' 2-D
// joints in px, with the joint names in kBodyJointNames order.
std::string jointsJsonLine(int frame, double seconds, const BodyTrackResult& r);

// The two views side by side, each with the true skeleton (white) and the tracked one (green).
RgbImage sideBySide(const sim::BodyFrame& frame, const BodyTrackResult& r);

}  // namespace chromocap::bodyeval
