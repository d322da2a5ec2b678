// The hand tracker, stage by stage as Figure 5-6: pick the search region (around the previous
// crop while tracking, the whole frame on loss), classify its colours, crop the glove by
// mean-shift, normalise to a tiny image, find the nearest database entries (§4.2 codes or
// brute force), blend them (Eq. 4.1) and place the blended hand in the camera frame from the
// crop. Each stage lives in its own file under core/src/tracker/ with its scratch sized at
// creation; TrackerStages switches the optional ones for the ablations of `chromocap evaluate`.
//
// track() allocates nothing: every buffer is sized by create() for the camera's resolution.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/colour_classifier.h"
#include "chromocap/database.h"
#include "chromocap/hamming_lookup.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/io.h"
#include "chromocap/lookup.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/status.h"
#include "chromocap/tiny_image.h"
#include "chromocap/tracked_pose.h"

#include <array>
#include <cstdint>
#include <memory>

namespace chromocap {

// Which nearest-neighbour search the tracker runs. Auto: the §4.2 Hamming lookup when the
// database has codes, else brute force. Hamming on a database without codes fails create().
enum class LookupMethod { Auto, BruteForce, Hamming };

// The optional stages (the ablations of Figures 6-7 and 6-10). Switching one off changes what
// track() computes, not how the other stages work.
struct TrackerStages {
  bool blend = true;   // §4.1.4 Eq. 4.1 over k neighbours; off: the nearest neighbour alone
  bool region = true;  // classify and search only around the previous crop while tracking
};

struct TrackerConfig {
  TrackerStages stages;
  LookupMethod lookup = LookupMethod::Auto;
  int rerank = static_cast<int>(kDefaultRerank);  // K of §4.2: Hamming candidates re-ranked exactly
  int neighbours = 10;                            // k of §4.1.4
  float colourThreshold = kDefaultColourThreshold;  // T of §5.3.1 (Mahalanobis units)
  int minGlovePixels = 150;   // fewer classified pixels than this: 'no glove'
  bool denoise = true;        // 3x3 two-thirds filter on the id map (stands in for §4.1.2's bilateral; see denoiseIds)
  MeanShiftParams crop;
  // While tracking, the search region's half side is (1 + regionMargin) times the previous
  // crop's, at least regionMinHalfSize pixels; the whole frame is searched again on loss and
  // every fullSearchInterval frames (0: only on loss).
  float regionMargin = 1.0f;
  int regionMinHalfSize = 48;
  int fullSearchInterval = 30;
  // Best-match distance (pixels of the tiny image) at which confidence falls to 1/e.
  float confidenceScalePx = 2.0f;

  Status validate() const;  // names the offending field
};

// Wall time of each stage of the last frame, nanoseconds (zero without a Clock).
struct StageTimes {
  std::uint64_t classify = 0, crop = 0, normalise = 0, lookup = 0, blend = 0, total = 0;
};

// Why a frame gave no pose. kFrameSize is a set-up fault (the tracker was built for another
// resolution than the source delivers) and deserves an error message; kNoGlove is a normal
// answer.
enum class TrackStatus { kOk, kNoGlove, kFrameSize };
const char* toString(TrackStatus status);

// What the last track() saw, for overlays, evaluation and debugging.
struct TrackerDiagnostics {
  TrackStatus status = TrackStatus::kOk;
  ImageRegion region;     // where the frame was classified and searched
  bool fullFrame = true;  // region is the whole frame (first frame, after a loss, periodic)
  int glovePixels = 0;    // classified glove pixels inside the region
  bool cropFound = false;
  Crop crop;
  TinyImage query;
  std::array<Neighbour, kMaxNeighbours> neighbours{};
  int neighbourCount = 0;
  StageTimes times;
};

class Tracker {
 public:
  // The database must have been rendered with the same garment colouring as the colour model
  // is for, and must outlive the tracker, as must the model. `clock` (optional) times the
  // stages.
  static Result<std::unique_ptr<Tracker>> create(const TrackerConfig& config,
                                                 const DatabaseView& database,
                                                 const HandModel& model,
                                                 const ColourModel& colours,
                                                 const CameraIntrinsics& camera,
                                                 const Clock* clock = nullptr);
  ~Tracker();

  // Estimates the pose in one frame. A frame of another size than the camera's, or one without
  // the glove, yields found = false with a neutral (zero) pose, joints, box and confidence;
  // diagnostics().status says which.
  TrackedPose track(const Frame& frame);
  // Forgets earlier frames (search region, history): the next frame is searched from scratch.
  void reset();

  void setWhiteBalance(const Mat3f& w);
  const TrackerDiagnostics& diagnostics() const { return diagnostics_; }
  // The classified colour ids of the last frame (background outside diagnostics().region).
  ConstIdImageView classified() const;
  const CameraIntrinsics& camera() const { return camera_; }
  const HandModel& model() const { return model_; }
  const TrackerConfig& config() const { return config_; }
  // The search create() chose (never Auto).
  LookupMethod lookupMethod() const;

 private:
  struct Pipeline;  // the stages and their scratch (core/src/tracker/pipeline.h)
  Tracker(const TrackerConfig& config, const DatabaseView& database, const HandModel& model,
          const CameraIntrinsics& camera, const Clock* clock, std::unique_ptr<Pipeline> pipeline);
  std::uint64_t now() const;
  TrackedPose notFound(const Frame& frame, TrackStatus why);

  TrackerConfig config_;
  const DatabaseView& database_;
  const HandModel& model_;
  CameraIntrinsics camera_;
  const Clock* clock_;
  std::unique_ptr<Pipeline> p_;
  TrackerDiagnostics diagnostics_;
};

}  // namespace chromocap
