// The white balance across frames (§5.3.1 recovery, §5.3.5): one object owning the current W,
// the cache of reference illuminations and the decisions about both.
//
// Per frame, in the tracker's order:
//  1. classify(): §5.3.1 step 1 on the region under the current W. When fewer than
//     recoveryFraction (40%) of the expected glove pixels classify, or fewer than the caller's
//     minimum for a glove at all, the region is re-classified (count only) under each cached
//     reference W and the one classifying the most pixels is kept, if it beats the current
//     one; the output is then the classification under it. The minimum is what recovers a
//     glove lost *because of* W: after a loss nothing is expected (no pose), and a W that had
//     drifted while the track went wrong would otherwise keep the glove unclassified for good
//     (a 10^6-frame soak lost it that way after 28,000 frames and never found it again).
//  2. (pose estimation, §5.3.3 refinement, IK: elsewhere)
//  3. update(): §5.3.5 from the final pose's rasterized patch map: the mean observed RGB of the
//     pixels under each patch, matched to the model mean of the patch's colour, weighted by
//     pixel count, gives W* = solveWhiteBalance(...) for the next frame. With fewer than
//     minColours colours among the patches with at least minPatchPixels pixels, or an
//     ill-conditioned system, W is kept. W* joins the cache when its Frobenius distance to
//     every cached W exceeds cacheDistance (0.5); a full cache drops its oldest entry but
//     the initial W (the set-up's, §5.2), which stays as the one reference no drift produced.
//
// Which pixels estimate W* (preferAgreeingPixels): pixels under the pose whose refined colour
// (the §5.3.3 classifier's output) is the patch's colour are free of the pose's misalignment
// (background and neighbouring patches under the rendered patch); but under a W far from the
// truth few pixels agree. So the tracker uses the agreeing pixels when they cover minColours
// colours and all pixels under the pose otherwise (white_balance_tracker_test measures both).
// Sized at creation; no allocation per call.
#pragma once

#include "chromocap/colour_classifier.h"
#include "chromocap/colour_model.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/status.h"
#include "chromocap/types.h"
#include "chromocap/white_balance.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace chromocap {

struct WhiteBalanceTrackerConfig {
  int cacheCapacity = 8;           // reference illuminations kept (>= 1)
  float cacheDistance = 0.5f;      // §5.3.5: min Frobenius distance for a new reference
  float recoveryFraction = 0.4f;   // §5.3.1: below this share of the expected pixels, search
  int minColours = 4;              // colours needed to re-estimate W (3..kColourCount)
  int minPatchPixels = 20;         // pixels a patch needs for its mean to count (>= 1)
  bool preferAgreeingPixels = true;
};

Status validateWhiteBalanceTrackerConfig(const WhiteBalanceTrackerConfig& config);

struct WhiteBalanceClassification {
  RegionClassification classification;  // of the output, under the W finally chosen
  bool searched = false;                 // the first pass fell below the recovery fraction
  bool switched = false;                 // and a cached W replaced the current one
};

struct WhiteBalanceUpdate {
  bool updated = false;   // W changed to W*
  bool cached = false;    // W* joined the references
  bool agreeing = false;  // estimated from the agreeing pixels only
  int colours = 0;        // colours that took part
  int pixels = 0;         // pixels that took part
};

class WhiteBalanceTracker {
 public:
  // `initial` (from §5.2's initialisation) is the current W and the first reference.
  static Result<WhiteBalanceTracker> create(const ColourModel& model, const Garment& garment,
                                            const Mat3f& initial,
                                            const WhiteBalanceTrackerConfig& config = {});

  // Back to the state create() left: W = initial, the only reference. No allocation (the
  // cache keeps its capacity), so a tracker can restart per frame (Tracker::reset()).
  void restart(const Mat3f& initial);

  const Mat3f& whiteBalance() const { return w_; }
  const WhiteBalanceQ12& whiteBalanceQ12() const { return wQ12_; }
  std::span<const Mat3f> references() const { return {cache_.data(), static_cast<std::size_t>(cacheCount_)}; }
  const WhiteBalanceTrackerConfig& config() const { return config_; }

  // Step 1 with recovery (above); arguments as ColourClassifier::classifyRegion, plus the
  // number of pixels the glove is expected to cover (e.g. the foreground mask's count inside
  // the region, or the previous pose's rendered area) and the fewest that make a glove at all
  // (0: only the expected count decides). No allocation.
  WhiteBalanceClassification classify(ColourClassifier& classifier, const RgbImageView& frame,
                                      const ImageRegion& region, const RegionClassifyOptions& options,
                                      int expectedGlovePixels, IdImageView out, int minGlovePixels = 0);

  // Step 5 (above). `posePatches`: the final pose rasterized, patch ids, the frame's size.
  // `refinedColours`: the region's refined colour map (region-sized) or empty. No allocation.
  WhiteBalanceUpdate update(const RgbImageView& frame, const ImageRegion& region,
                            ConstIdImageView posePatches, ConstIdImageView refinedColours);

 private:
  WhiteBalanceTracker(const ColourModel& model, const Garment& garment, const Mat3f& initial,
                      const WhiteBalanceTrackerConfig& config);
  void setCurrent(const Mat3f& w);
  bool addReference(const Mat3f& w);
  void accumulate(const RgbImageView& frame, const ImageRegion& region, ConstIdImageView posePatches,
                  ConstIdImageView refinedColours);

  WhiteBalanceTrackerConfig config_;
  std::array<Vec3f, kColourCount> modelMean_{};
  std::array<std::uint8_t, kPatchCount + 1> patchColour_{};
  Mat3f w_ = Mat3f::Identity();
  WhiteBalanceQ12 wQ12_{};
  std::vector<Mat3f> cache_;  // capacity fixed at creation
  int cacheCount_ = 0;
  int cacheNext_ = 1;         // the slot the next reference takes once full (0: the initial W)
  // Per patch: RGB sums and counts of all pixels under the pose, and of the agreeing ones.
  std::array<std::array<std::uint64_t, 3>, kPatchCount + 1> sumAll_{}, sumAgree_{};
  std::array<std::uint32_t, kPatchCount + 1> countAll_{}, countAgree_{};
};

}  // namespace chromocap
