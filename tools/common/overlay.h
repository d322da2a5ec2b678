// Pictures a person can look at: the tracked hand drawn over the frame next to ground truth.
#pragma once

#include "chromocap/camera.h"
#include "chromocap/garment.h"
#include "chromocap/hand_model.h"
#include "chromocap/image.h"
#include "chromocap/rasterizer.h"
#include "chromocap/types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace chromocap::eval {

using Rgb = std::array<std::uint8_t, 3>;

// A line of the given width (pixels) and a filled disc; both clip at the image border.
void drawLine(RgbImage& image, Vec2f a, Vec2f b, Rgb colour, float width = 2.0f);
void drawDisc(RgbImage& image, Vec2f centre, float radius, Rgb colour);

// The 21-joint skeleton as lines between joints and dots at them.
void drawSkeleton(RgbImage& image, const Joints2& joints, Rgb colour);

// Blends the estimated hand, rendered with the garment's colours, over the frame.
class HandOverlay {
 public:
  HandOverlay(const HandModel& model, const Garment& garment, const CameraIntrinsics& camera);
  void draw(RgbImage& image, const HandPose& pose, float opacity = 0.55f);

 private:
  const HandModel& model_;
  Garment garment_;
  CameraIntrinsics camera_;
  Rasterizer rasterizer_;
  PosedMesh posed_;
  Image<std::uint8_t> patchIds_;
};

// Copies `tile` into `strip` at (x0, y0), scaling by 1/`shrink` (box filter).
void pasteShrunk(RgbImage& strip, const RgbImage& tile, int x0, int y0, int shrink);

// A short text label in a 5x7 pixel font (digits, capitals, a few signs), scaled by `scale`.
void drawLabel(RgbImage& image, int x, int y, const char* text, Rgb colour, int scale = 2);

}  // namespace chromocap::eval
