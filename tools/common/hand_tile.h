// The demo's picture of one frame, cropped around the glove so the hand is large enough to
// judge: three square panels side by side, all showing the same square of the frame —
//   truth     the frame with the true skeleton,
//   estimate  the frame with the tracked hand rendered in the glove's colours, its skeleton
//             and the joint error,
//   ids       the tracker's classified colour ids (§5.3.1 / §5.3.3) in the garment's colours,
//             with the glove box the tracker looked up (§4.1.2) and its search region.
#pragma once

#include "overlay.h"

#include "chromocap/garment.h"
#include "chromocap/image.h"
#include "chromocap/tracked_pose.h"
#include "chromocap/types.h"

namespace chromocap::eval {

// A square of the frame, [x, x + side) x [y, y + side) in frame pixels; it may reach past the
// frame's border (that part is painted kOutside).
struct SquareCrop {
  float x = 0.0f, y = 0.0f, side = 1.0f;
  // A frame point in the coordinates of a panel of `panel` pixels.
  Vec2f toPanel(Vec2f p, int panel) const {
    return (p - Vec2f(x, y)) * (static_cast<float>(panel) / side);
  }
};

inline constexpr Rgb kOutside{48, 48, 48};

// The square around the true joints and, when the glove was found, the estimated joints and the
// glove box, grown by `margin` x its side on every side and at least `minSide` pixels.
SquareCrop handSquare(const Joints2& truth, const TrackedPose& estimate, float margin = 0.2f,
                      float minSide = 96.0f);

// The crop resampled to panel x panel: bilinear for the picture, nearest for the id map (ids
// are labels). Colour id c is painted garment.albedo[c - 1], the background black.
RgbImage cropPicture(const RgbImageView& frame, const SquareCrop& crop, int panel);
RgbImage cropIds(ConstIdImageView ids, const Garment& garment, const SquareCrop& crop, int panel);

// An axis-aligned rectangle outline in panel pixels (frame coordinates mapped through `crop`).
void drawBox(RgbImage& panel, const SquareCrop& crop, float x, float y, float width, float height,
             Rgb colour);

struct TileFrame {
  const RgbImage* image = nullptr;   // the frame as the camera saw it
  int index = 0;                     // frame number (labelled)
  const Joints2* truth = nullptr;    // ground-truth 2-D joints
  const TrackedPose* pose = nullptr; // the tracker's answer
  float errorMm = 0.0f;              // root-relative joint error (labelled when found)
  ConstIdImageView classified;       // Tracker::classified() of this frame
  ImageRegion region;                // TrackerDiagnostics::region of this frame
};

// Draws the tiles; owns the overlay renderer (its scratch is sized once).
class HandTileRenderer {
 public:
  HandTileRenderer(const HandModel& model, const Garment& garment, const CameraIntrinsics& camera,
                   int panel = 200);
  int panel() const { return panel_; }
  int tileWidth() const { return 3 * panel_ + 2 * kGap; }
  int tileHeight() const { return panel_; }
  RgbImage render(const TileFrame& frame);

  static constexpr int kGap = 2;  // pixels between the panels

 private:
  Garment garment_;
  HandOverlay overlay_;
  int panel_;
};

}  // namespace chromocap::eval
