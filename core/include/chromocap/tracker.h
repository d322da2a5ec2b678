// The hand tracker of §4.1 (v0): classify colours, crop the glove by mean-shift, normalise to
// a tiny image, find the nearest database entries, blend them (Eq. 4.1) and place the blended
// hand in the camera frame from the crop. Hamming codes (§4.2), IK (§4.3) and adaptive white
// balance (§5.3) plug in behind the same interface.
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

struct TrackerConfig {
  LookupMethod lookup = LookupMethod::Auto;
  int rerank = static_cast<int>(kDefaultRerank);  // K of §4.2: Hamming candidates re-ranked exactly
  int neighbours = 10;                            // k of §4.1.4
  float colourThreshold = kDefaultColourThreshold;  // T of §5.3.1 (Mahalanobis units)
  int minGlovePixels = 150;   // fewer classified pixels than this: 'no glove'
  bool denoise = true;        // 3x3 two-thirds filter on the id map (stands in for §4.1.2's bilateral; see denoiseIds)
  MeanShiftParams crop;
  // Best-match distance (pixels of the tiny image) at which confidence falls to 1/e.
  float confidenceScalePx = 2.0f;

  Status validate() const;  // names the offending field
};

// Wall time of each stage of the last frame, nanoseconds (zero without a Clock).
struct StageTimes {
  std::uint64_t classify = 0, crop = 0, normalise = 0, lookup = 0, blend = 0, total = 0;
};

// What the last track() saw, for overlays, evaluation and debugging.
struct TrackerDiagnostics {
  int glovePixels = 0;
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
  // is for, and must outlive the tracker. `clock` (optional) times the stages.
  static Result<std::unique_ptr<Tracker>> create(const TrackerConfig& config,
                                                 const DatabaseView& database,
                                                 const HandModel& model,
                                                 const ColourModel& colours,
                                                 const CameraIntrinsics& camera,
                                                 const Clock* clock = nullptr);

  // Estimates the pose in one frame. A frame of another size than the camera's, or one without
  // the glove, yields found = false with a neutral (zero) pose and zero confidence.
  TrackedPose track(const Frame& frame);

  void setWhiteBalance(const Mat3f& w) { classifier_.setWhiteBalance(w); }
  const TrackerDiagnostics& diagnostics() const { return diagnostics_; }
  ConstIdImageView classified() const { return ids_.view(); }
  const CameraIntrinsics& camera() const { return camera_; }
  const HandModel& model() const { return model_; }
  // The search create() chose (never Auto).
  LookupMethod lookupMethod() const { return hamming_ ? LookupMethod::Hamming : LookupMethod::BruteForce; }

 private:
  Tracker(const TrackerConfig& config, const DatabaseView& database, const HandModel& model,
          const ColourModel& colours, const CameraIntrinsics& camera, const Clock* clock,
          std::unique_ptr<HammingLookup> hamming);
  std::uint64_t now() const;
  HandPose placeInCamera(const BlendedEstimate& blended) const;
  TrackedPose notFound(const Frame& frame) const;

  TrackerConfig config_;
  const DatabaseView& database_;
  const HandModel& model_;
  CameraIntrinsics camera_;
  const Clock* clock_;
  ColourClassifier classifier_;
  std::size_t search(const TinyImage& query, std::span<Neighbour> out);

  std::unique_ptr<BruteForceLookup> bruteForce_;  // exactly one of the two is set
  std::unique_ptr<HammingLookup> hamming_;
  Image<std::uint8_t> raw_;  // classified ids before denoising
  Image<std::uint8_t> ids_;
  TrackerDiagnostics diagnostics_;
};

}  // namespace chromocap
