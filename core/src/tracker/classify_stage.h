// §5.3.1 step 1 over the classified region: white balance W, Gaussian classes, the 3x3
// majority denoise and the glove count in one pass (ColourClassifier::classifyRegion), and,
// with the white-balance stage, the §5.3.1 recovery search over cached illuminations and the
// §5.3.5 update of W for the next frame (WhiteBalanceTracker).
//
// The id map is frame-sized and kept background outside the current region (the previous
// region is cleared first): the crop and the tiny image may reach outside the region.
#pragma once

#include "chromocap/colour_classifier.h"
#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/status.h"
#include "chromocap/white_balance_tracker.h"

#include <cstdint>

namespace chromocap::tracking {

class BackgroundStage;

struct ClassifyStageConfig {
  float threshold = kDefaultColourThreshold;
  bool denoise = true;
  bool adaptWhiteBalance = true;  // the §5.3.1 recovery and §5.3.5 update
  WhiteBalanceTrackerConfig whiteBalance;
};

class ClassifyStage {
 public:
  static Result<ClassifyStage> create(const ColourModel& colours, const Garment& garment,
                                      int width, int height, const ClassifyStageConfig& config);

  // Classifies `region` of the frame-sized `image`; returns the glove pixels in it.
  // `expectedPixels`: what the glove is expected to cover (the last pose's rendered area; 0 on
  // the first frame after a loss). The cached illuminations are searched when fewer than 40%
  // of that, or fewer than `minPixels` (a glove at all; 0: never for that reason), classify.
  int classify(const RgbImageView& image, const ImageRegion& region, int expectedPixels,
               int minPixels, bool& recoverySearched);
  // §5.3.5: W for the next frame from the final pose's rasterized patch map (frame-sized) and
  // the region's refined colour map (region-sized, may be empty). No-op without adaptation.
  void updateWhiteBalance(const RgbImageView& image, const ImageRegion& region,
                          ConstIdImageView posePatches, ConstIdImageView refinedColours);

  // A static camera's background (background_stage.h): every later classify() masks its region
  // with the foreground first, so a pixel of the learnt scene is background whatever its colour.
  // The stage must outlive this one (both live in the tracker's pipeline); nullptr: no mask.
  void useBackground(BackgroundStage* background) { background_ = background; }

  void setWhiteBalance(const Mat3f& w);
  const Mat3f& whiteBalance() const { return whiteBalance_.whiteBalance(); }
  const WhiteBalanceQ12& whiteBalanceQ12() const { return whiteBalance_.whiteBalanceQ12(); }
  ConstIdImageView ids() const { return ids_.view(); }
  // The same map for a stage that removes ids from the last region (the silhouette gate); it
  // may only set ids to background, so that clear() and keepOnly() still cover every id.
  IdImageView editableIds() { return ids_.view(); }
  void clear();
  // Clears every glove id of the last region outside `keep` (frame pixels): after the crop,
  // what is not the hand does not enter the tiny image.
  void keepOnly(const ImageRegion& keep);
  // A new session: clear() and back to the set-up W, with its cache of illuminations emptied.
  void restart();

 private:
  ClassifyStage(ColourClassifier classifier, WhiteBalanceTracker whiteBalance,
                const ColourModel& colours, const Garment& garment, int width, int height,
                const ClassifyStageConfig& config);

  ColourClassifier classifier_;
  WhiteBalanceTracker whiteBalance_;  // holds W (fixed when adaptWhiteBalance is off)
  Mat3f setUp_ = Mat3f::Identity();   // the set-up W (setWhiteBalance), restart()'s
  const ColourModel& colours_;
  const Garment& garment_;
  ClassifyStageConfig config_;
  Image<std::uint8_t> ids_;
  ImageRegion written_;  // the part of ids_ that may hold glove ids
  BackgroundStage* background_ = nullptr;
};

}  // namespace chromocap::tracking
