// The pose prior as a gate on the classified pixels (§5.3.3's d, used before the crop): the
// previous frame's tracked pose, rasterized, says where the glove can be in this frame; a
// classified pixel farther from that silhouette than any plausible motion of the hand between
// two frames is not the glove, whatever its colour, and is cleared before the crop, the tiny
// image and the IK see it.
//
// Why a distance gate and not a connected-component test: a glove-coloured object that
// *touches* the hand (a purple mug under the wrist, a magenta box at the fingertips: Figure
// 5-3's clutter on a real desk) is one connected component with the hand, so keeping the
// components that overlap the prediction keeps the object too. The distance gate cuts the
// object at a fixed reach from the hand's predicted outline; what remains of it is a band
// `reach` wide along the contact, instead of the whole object that the crop's growth across
// small gaps (seededCrop) would otherwise take in and the lookup would read as part of the hand.
//
// The reach is the motion between two frames that the gate allows: a fraction of the hand's
// size (a finger that flexes or spreads between two frames at 30 fps moves its tip by a part of
// its length, which is a fixed part of the hand) plus half the last frame's motion, and the
// silhouette is moved by the last frame's motion (constant velocity) before it is compared.
// The gate is a prediction and can be wrong (a hand faster than that, a wrong track): when the
// gated pixels explain less than `minExplained` of the predicted area, it stands aside for the
// frame and the crop grows as without it, so the gate never loses a hand that a frame without
// it would have found.
//
// A fixed reach alone lets an object that stays against the hand in by a band every frame: the
// pose grows toward the band, the next prediction covers it and admits the next band. The
// image area of a hand changes little between two frames, so the gate also caps what it keeps
// at maxGrowth x the predicted area, keeping the pixels nearest the prediction (the hand's
// moved parts are nearer than an object's far side).
//
// The distance is a 3-4 chamfer transform (Borgefors 1986; within 8% of Euclidean) over the
// silhouette's box grown by the reach, in integers; all scratch is frame-sized and made once.
#pragma once

#include "chromocap/image.h"
#include "chromocap/silhouette_gate_params.h"
#include "chromocap/types.h"

#include <cstdint>
#include <vector>

namespace chromocap::tracking {

// What apply() did with a frame.
struct GateResult {
  bool applied = false;  // false: no prediction, or it explained too little (stood aside)
  int kept = 0;          // glove pixels inside the reach
  int cut = 0;           // glove pixels cleared (0 when not applied)
  bool limited = false;  // more than maxGrowth x the predicted area was in reach: the reach shrank
  int reach = 0;         // the reach applied, pixels (when applied)
};

class SilhouetteGate {
 public:
  SilhouetteGate(int width, int height, const SilhouetteGateParams& params);

  // The final pose of this frame, rasterized: `silhouette` (frame-sized, non-background = the
  // glove), written inside `rendered`; `handSide` the hand box's longer side in pixels.
  // Prepares the gate for the next frame. A silhouette with no pixel forgets.
  void predict(ConstIdImageView silhouette, const ImageRegion& rendered, int handSide);
  // No prediction (first frame, after a loss): apply() stands aside until the next predict().
  void forget();
  bool armed() const { return armed_; }

  // Clears the glove ids of `region` (frame pixels; `ids` frame-sized) that lie beyond the
  // reach of the moved silhouette, unless the kept ones explain less than minExplained of the
  // predicted area (then nothing changes). When more than maxGrowth x the predicted area lies
  // within the reach, the reach shrinks to the largest whole-pixel distance that keeps at most
  // that much (GateResult::limited). No allocation.
  GateResult apply(IdImageView ids, const ImageRegion& region);

  // Whether frame pixel (x, y) is within the reach of the moved prediction (armed only).
  bool allows(int x, int y) const;
  // Whether frame pixel (x, y) is within `pixels` of the moved prediction (armed only).
  bool within(int x, int y, int pixels) const;
  int handSide() const { return handSide_; }  // the last predict()'s hand box side, pixels
  // Frame pixels whose distance to the moved prediction is known (armed only): the silhouette's
  // box grown by the reach, moved. After an applied apply() no glove pixel lies outside it.
  ImageRegion movedBox() const;
  // Row y's distances (3 x pixels, chamfer) to the moved prediction: frame pixel (x, y) of
  // movedBox() has distance row[x - shiftX()]; nullptr when y is outside movedBox().
  const std::uint16_t* movedDistanceRow(int y) const;
  static constexpr int kUnitsPerPixel = 3;
  int reach() const { return reach_; }
  int area() const { return area_; }  // the prediction's pixels
  int shiftX() const { return shiftX_; }
  int shiftY() const { return shiftY_; }

 private:
  void chamfer();

  int width_, height_;
  SilhouetteGateParams params_;
  Image<std::uint16_t> distance_;  // 3 x pixels to the silhouette, inside box_
  std::vector<int> admitted_;      // apply's scratch: kept glove pixels per whole-pixel distance
  ImageRegion box_;                // the silhouette's box grown by the reach
  bool armed_ = false;
  bool haveCentre_ = false;
  int area_ = 0;                   // the silhouette's pixels
  int reach_ = 0;
  int handSide_ = 0;
  int shiftX_ = 0, shiftY_ = 0;    // the last frame's motion, applied to the prediction
  float centreX_ = 0.0f, centreY_ = 0.0f;  // the silhouette's centroid
};

}  // namespace chromocap::tracking
