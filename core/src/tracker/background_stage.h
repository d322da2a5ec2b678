// §5.1 (last paragraph), optional: background subtraction for a static camera
// (TrackerConfig::staticCamera). A BackgroundModel of the frames says which pixels differ from
// the scene the camera sees without the hand; the §5.1 localisation and the colour
// classifications (§5.3.1 and §5.3.3) treat the others as background, so a glove-coloured
// object that stands still (Figure 5-3's distractors, a mug against the hand) is not glove
// once the model has seen its pixels.
//
// The model learns each frame outside the tracked hand's box, grown (the freeze), so the hand
// is never learnt while it is tracked, however long it holds still. The start: the hand is in
// the first frame, and a pixel is only background after the model has seen it without the
// hand (BackgroundModel's learnUpdates agreeing updates in a row; an unknown pixel is
// foreground), so the pixels under the first frames' hand box stay foreground until the hand
// has moved off them.
//
// A lost track: the hand may still be there (turned edge-on, too few pixels classified) and
// still, so the last box stays frozen for holdFrames frames after the loss. It is not frozen
// forever: a hand that left must not leave a hole in the model that never learns the scene
// behind it (an object put down there, the light changing), so after holdFrames the whole
// frame learns again; a hand still standing there is then learnt after the model's time
// constant and found again when it moves.
//
// Cost (docs/RESULTS.md "session 9: background subtraction"): the update learns every
// updateRowStride-th row a frame, the first row rotating, so every pixel learns every
// updateRowStride-th frame; the foreground is computed only where the locator or a classifier
// reads (the search region, the classified region). No allocation after create().
#pragma once

#include "chromocap/background_model.h"
#include "chromocap/image.h"
#include "chromocap/status.h"
#include "chromocap/tracker.h"

#include <cstdint>

namespace chromocap::tracking {

class BackgroundStage {
 public:
  static Result<BackgroundStage> create(const StaticCameraConfig& config, int width, int height);

  // Writes the foreground of `region` (clipped to the frame) into the mask: 1 foreground,
  // 0 background. The rest of the mask keeps what earlier calls wrote.
  void mask(const RgbImageView& frame, const ImageRegion& region);
  // Frame-sized; valid inside the regions mask() was given this frame.
  ConstIdImageView foreground() const { return mask_.view(); }

  // Learns the frame once it is tracked: `hand` is the hand's box this frame (frame pixels),
  // or empty when no glove was found (then the hold above).
  void learn(const RgbImageView& frame, const ImageRegion& hand);
  // Nothing learnt, nothing held (a new scene).
  void forget();

  // The region the last learn() left out.
  const ImageRegion& frozen() const { return frozen_; }
  const BackgroundModel& model() const { return model_; }

 private:
  BackgroundStage(BackgroundModel model, const StaticCameraConfig& config, int width, int height)
      : model_(std::move(model)), config_(config), mask_(width, height, 1) {}

  BackgroundModel model_;
  StaticCameraConfig config_;
  Image<std::uint8_t> mask_;
  ImageRegion frozen_;
  ImageRegion held_;   // the last tracked hand's freeze
  int holdLeft_ = 0;   // frames the held freeze still applies after a loss
  int firstRow_ = 0;   // the rotating row phase of the subsampled update
};

}  // namespace chromocap::tracking
