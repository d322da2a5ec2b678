// Settings of the tracker's cut of an object touching the hand on an ungated frame
// (core/src/tracker/touch_cut.h): which same-colour components of the crop are tried for
// removal, and how much better the lookup must match without one.
#pragma once

#include "chromocap/status.h"

namespace chromocap {

inline constexpr int kMaxTouchCandidates = 4;  // TouchCutParams::candidates

struct TouchCutParams {
  int candidates = 3;      // components tried per round (the largest reaching the box's border); 0: off
  int rounds = 2;          // removals at most (a striped object is a component per stripe)
  float minShare = 0.05f;  // of the box's glove pixels: a component smaller than about one of the
                           // glove's 20 patches changes the crop little and is not tried
  float margin = 0.1f;     // a removal is kept when the lookup distance falls below (1 - margin) x
                           // the current one: the database must prefer the crop without it clearly
};

// candidates in [0, kMaxTouchCandidates], rounds in [1, 8], minShare in [0, 1], margin in
// [0, 1); the message names the field (tracker.touch_cut.*).
Status validateTouchCutParams(const TouchCutParams& params);

}  // namespace chromocap
