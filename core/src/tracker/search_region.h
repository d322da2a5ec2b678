// Where the tracker looks in a frame (the "frame cost" of a Cortex-A53): while the glove is
// tracked, only a region around the previous crop is classified and searched; on loss, on the
// first frame and every `fullSearchInterval` frames, the whole frame is (so a hand that jumps
// out of the region or a second hand is picked up again within a fraction of a second).
#pragma once

#include "chromocap/image.h"
#include "chromocap/mean_shift_crop.h"

namespace chromocap::tracking {

struct SearchRegionParams {
  float margin = 1.0f;         // the region's half side = (1 + margin) * previous crop half side
  int minHalfSize = 48;        // pixels: a small, distant hand still gets room to move
  int fullSearchInterval = 30; // frames; 0: never (only on loss)
};

class SearchRegion {
 public:
  SearchRegion(int width, int height, const SearchRegionParams& params)
      : width_(width), height_(height), params_(params) {}

  // The region for the next frame, and whether it is the whole frame.
  ImageRegion next();
  bool fullFrame() const { return full_; }
  // next() gave the whole frame although the glove is tracked (the periodic search).
  bool periodic() const { return full_ && tracking_; }
  // The region around the previous crop (valid while tracking).
  ImageRegion aroundLast() const;
  // What the frame found: the crop (in frame pixels) or a loss.
  void found(const Crop& crop);
  void lost();

 private:
  int width_, height_;
  SearchRegionParams params_;
  bool tracking_ = false;
  bool full_ = true;
  int sinceFull_ = 0;
  Crop last_;
};

// The hand's box (the crop's grown extent) widened by kHandMargin of its longer side on each
// side, inside `classified`: where the stages after the lookup look for the hand. The box
// already holds every glove pixel connected to the hand; the margin gives pose-assisted
// classification room for the fingertip pixels that colour alone missed, and stays small, so
// that an object beside the hand stays out.
inline constexpr float kHandMargin = 0.0625f;
ImageRegion handRegion(const ImageRegion& hand, const ImageRegion& classified);

}  // namespace chromocap::tracking
