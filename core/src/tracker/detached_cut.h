// The silhouette gate's second test (silhouette_gate.h): a classified region that is not
// connected to the predicted hand is not the hand. The gate keeps every glove pixel within its
// reach of the moved prediction, and the reach is wide (a fifth of the hand) because a hand
// moves; a glove-coloured object that lies *near* the hand without touching it (the corner of a
// striped mousepad beside the fingertips, Figure 5-3) falls inside that reach, the crop's growth
// across small gaps takes it in, the tiny image and the IK read it as part of the hand, the pose
// grows toward it and the next prediction admits more of it.
//
// So after the gate, only the glove pixels 8-connected (no gap) to a pixel that lies within
// `attachReach` of the moved prediction are kept; every other glove pixel of the region is
// cleared. A hand is connected to its own prediction (a finger cut from the palm by a shading
// seam still overlaps where its patch was predicted); what is cleared is what neither overlaps
// the prediction nor touches something that does. An object *touching* the hand is one
// component with it and stays (the gate's reach bounds it). Like the gate, the cut stands aside
// when what it would keep explains less than `minExplained` of the predicted area.
//
// The same pixels are then kept from §5.3.3's re-classification (refine_stage.h), which looks
// at the whole hand box again from the frame: allowed() is 0 on every pixel this cut cleared and
// on the static camera's background, so the IK's centroids and its silhouette's observed outline
// (§5.3.4) do not take the object back in. Not on what the gate's reach cleared: there the
// re-classification, whose prior is this frame's looked-up pose and not the last frame's, is
// what finds a hand that moved faster than the reach (measured: masking it too cost the desk's
// medley at seed 1 1.0 mm; docs/RESULTS.md, session 10).
//
// Cost: one read per pixel of the gate's moved box (after the gate no glove pixel lies outside
// it); only when some glove pixel there is beyond attachReach, a second pass that fills from the
// seeds into those, and a clearing pass only when something is detached. The kept marks are
// stamps, so nothing is cleared per call. Scratch frame-sized, made once.
#pragma once

#include "chromocap/image.h"
#include "chromocap/types.h"

#include <cstdint>
#include <vector>

namespace chromocap::tracking {

class SilhouetteGate;

struct DetachedCutResult {
  bool applied = false;  // false: it would have kept too little of the prediction (nothing cleared)
  int kept = 0;          // glove pixels connected to the prediction
  int cut = 0;           // glove pixels cleared
};

class DetachedCut {
 public:
  DetachedCut(int width, int height);

  // Clears the glove ids of `region` (frame pixels; `ids` frame-sized, already gated) that are
  // not 8-connected to a glove pixel within `attachReach` pixels of the armed `gate`'s moved
  // prediction, unless the kept ones are fewer than `minExplained` x the prediction's area, and
  // writes allowed() over `region`. `foreground`: the static camera's mask (frame-sized,
  // 0 = background) or empty. No allocation.
  DetachedCutResult apply(IdImageView ids, const ImageRegion& region, const SilhouetteGate& gate,
                          int attachReach, float minExplained, ConstIdImageView foreground = {});

  // Frame-sized: 0 on the pixels the last apply() cleared and, inside its region, on the static
  // camera's background; 1 elsewhere. The refine stage's foreground mask for the frame.
  ConstIdImageView allowed() const { return allowed_.view(); }

 private:
  void resetAllowed();
  std::uint16_t nextStamp();

  int width_, height_;
  Image<std::uint16_t> stamp_;       // == this call's stamp: connected to the prediction
  std::uint16_t stamp_value_ = 0;
  Image<std::uint8_t> allowed_;      // see allowed(); all ones but where the last call wrote
  std::vector<std::int32_t> stack_;  // flood fill: pixel indices, each pushed at most once
  std::vector<std::size_t> cutPixels_;  // the last call's cleared pixels (allowed_ 0 there)
  std::size_t cutCount_ = 0;
  ImageRegion masked_{};             // where the last call copied the static camera's mask
};

}  // namespace chromocap::tracking
