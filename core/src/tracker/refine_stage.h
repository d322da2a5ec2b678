// §5.3.3 step 3: the region re-classified with the rasterized prediction r_b as a prior, and
// every classified pixel labelled with the predicted patch nearest to it of its colour (each
// colour covers two patches) — the observed patch map the IK's centroids come from (§5.3.4).
//
// With the pose-assisted stage off, the same classifier runs with C = 0 and the §5.3.1
// threshold: pixels are classified by colour alone and only the patch labels use the pose
// (the IK needs them either way).
#pragma once

#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/pose_assisted_classifier.h"
#include "chromocap/status.h"

#include <cstdint>

namespace chromocap::tracking {

class RefineStage {
 public:
  static Result<RefineStage> create(const ColourModel& colours, const Garment& garment,
                                    int width, int height, const PoseAssistedConfig& config);

  // Classifies `region` of the frame; `predicted` is r_b's patch map (frame-sized), `cropSide`
  // the crop's side in pixels (the thesis' s). Returns the pixels classified.
  int refine(const RgbImageView& frame, const ImageRegion& region, const WhiteBalanceQ12& w,
             ConstIdImageView predicted, float cropSide);

  // A static camera's foreground mask (frame-sized, background_stage.h), read inside each later
  // refine()'s region: the classify stage has masked that region this frame. Empty: no mask.
  void useForeground(ConstIdImageView foreground) { foreground_ = foreground; }

  // Frame-sized, background outside the last region.
  ConstIdImageView patches() const { return patches_.view(); }
  // The last region's refined colours (region-sized).
  ConstIdImageView regionColours() const { return subView(colours_.view(), written_); }

 private:
  RefineStage(PoseAssistedClassifier classifier, int width, int height);
  void clear();

  PoseAssistedClassifier classifier_;
  Image<std::uint8_t> colours_;
  Image<std::uint8_t> patches_;
  ImageRegion written_;
  ConstIdImageView foreground_{};
};

}  // namespace chromocap::tracking
