// Cutting an object that touches the hand out of a crop that no pose prediction gated (the
// first frame, a whole-frame search after a loss or a release): failure (a) of issue 8.
//
// With no previous pose the silhouette gate has nothing to cut by, and the crop's growth
// across small gaps (seededCrop) takes a glove-coloured object that touches the hand in with
// it: a purple mug under the wrist, a magenta ellipse at the fingertips. Such an object is one
// connected component with the hand in the glove/background map, but not in the colour map:
// it is one colour, and the glove's patches of that colour are only a part of the hand (each
// colour is on two of its twenty patches, §3.3). So the crop's glove pixels are split into
// same-colour components (4-connected), and the largest few that reach the hand box's border
// (an object that widens the box reaches its border) are candidates for removal. When the
// crop's lookup confidence is poor (below keepTrackConfidence), the tracker removes each in
// turn, crops and looks up again, and keeps a removal only when the §4.2 lookup distance
// improves by a margin (Tracker::cutTouching): the database holds hands only,
// so a crop without the object matches it better, and removing one of the hand's own patches
// leaves a hole that matches worse. The lookup decides; the components only propose.
//
// All scratch is frame-sized and made at construction; label() is one flood fill over the box
// with an explicit stack, so the cost is a few reads per pixel of the hand's box. No
// allocation after construction.
#pragma once

#include "chromocap/image.h"
#include "chromocap/touch_cut_params.h"
#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace chromocap::tracking {

class TouchCut {
 public:
  TouchCut(int width, int height, const TouchCutParams& params);

  // Labels the same-colour components of `ids` (frame-sized) inside `box`, keeps a copy of the
  // box's ids for restore(), and returns how many candidates it proposes (at most
  // params.candidates, largest first): components that touch the box's border and hold at
  // least minShare of its glove pixels.
  int label(ConstIdImageView ids, const ImageRegion& box);
  int candidatePixels(int i) const { return candidates_[static_cast<std::size_t>(i)].pixels; }
  // Sets candidate i's pixels of the labelled box to background.
  void clear(IdImageView ids, int i) const;
  // Writes the labelled box's ids back as label() saw them.
  void restore(IdImageView ids) const;

 private:
  struct Candidate {
    std::uint32_t label = 0;
    int pixels = 0;
  };
  void offer(std::uint32_t label, int pixels);

  int width_, height_;
  TouchCutParams params_;
  Image<std::uint32_t> labels_;   // component per pixel of box_ (0: background)
  Image<std::uint8_t> saved_;     // box_'s ids as label() saw them
  std::vector<std::int32_t> stack_;  // flood fill: a pixel is pushed at most once
  ImageRegion box_;
  int count_ = 0;
  std::array<Candidate, kMaxTouchCandidates> candidates_{};
};

}  // namespace chromocap::tracking
