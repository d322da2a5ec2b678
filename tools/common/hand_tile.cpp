#include "hand_tile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace chromocap::eval {

namespace {

constexpr Rgb kTruthColour{255, 255, 255};
constexpr Rgb kEstimateColour{40, 255, 60};
constexpr Rgb kLostColour{255, 60, 40};
constexpr Rgb kBoxColour{255, 255, 255};
constexpr Rgb kRegionColour{255, 200, 0};

struct Bounds {
  float x0 = std::numeric_limits<float>::max(), y0 = std::numeric_limits<float>::max();
  float x1 = std::numeric_limits<float>::lowest(), y1 = std::numeric_limits<float>::lowest();
  void add(float x, float y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

Joints2 toPanel(const Joints2& joints, const SquareCrop& crop, int panel) {
  Joints2 out;
  for (std::size_t i = 0; i < joints.size(); ++i) out[i] = crop.toPanel(joints[i], panel);
  return out;
}

void paste(RgbImage& into, const RgbImage& panel, int x0) {
  for (int y = 0; y < panel.height() && y < into.height(); ++y)
    std::memcpy(into.pixel(x0, y), panel.view().pixel(0, y), static_cast<std::size_t>(3 * panel.width()));
}

}  // namespace

SquareCrop handSquare(const Joints2& truth, const TrackedPose& estimate, float margin, float minSide) {
  Bounds b;
  for (const Vec2f& j : truth) b.add(j.x(), j.y());
  if (estimate.found) {
    for (const Vec2f& j : estimate.joints2) b.add(j.x(), j.y());
    b.add(estimate.box.x, estimate.box.y);
    b.add(estimate.box.x + estimate.box.width, estimate.box.y + estimate.box.height);
  }
  const float side = std::max(minSide, (1.0f + 2.0f * margin) * std::max(b.x1 - b.x0, b.y1 - b.y0));
  const float cx = 0.5f * (b.x0 + b.x1), cy = 0.5f * (b.y0 + b.y1);
  return {cx - 0.5f * side, cy - 0.5f * side, side};
}

RgbImage cropPicture(const RgbImageView& frame, const SquareCrop& crop, int panel) {
  RgbImage out(panel, panel);
  const float step = crop.side / static_cast<float>(panel);
  for (int y = 0; y < panel; ++y) {
    // Pixel centres: panel pixel (x, y) samples frame point crop + (x + 0.5) * step.
    const float fy = crop.y + (static_cast<float>(y) + 0.5f) * step - 0.5f;
    for (int x = 0; x < panel; ++x) {
      const float fx = crop.x + (static_cast<float>(x) + 0.5f) * step - 0.5f;
      std::uint8_t* o = out.pixel(x, y);
      const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
      if (ix < 0 || iy < 0 || ix + 1 >= frame.width || iy + 1 >= frame.height) {
        std::memcpy(o, kOutside.data(), 3);
        continue;
      }
      const float ax = fx - static_cast<float>(ix), ay = fy - static_cast<float>(iy);
      const std::uint8_t* p00 = frame.pixel(ix, iy);
      const std::uint8_t* p10 = frame.pixel(ix + 1, iy);
      const std::uint8_t* p01 = frame.pixel(ix, iy + 1);
      const std::uint8_t* p11 = frame.pixel(ix + 1, iy + 1);
      for (int c = 0; c < 3; ++c) {
        const float top = p00[c] + ax * static_cast<float>(p10[c] - p00[c]);
        const float bottom = p01[c] + ax * static_cast<float>(p11[c] - p01[c]);
        o[c] = static_cast<std::uint8_t>(std::lround(top + ay * (bottom - top)));
      }
    }
  }
  return out;
}

RgbImage cropIds(ConstIdImageView ids, const Garment& garment, const SquareCrop& crop, int panel) {
  RgbImage out(panel, panel);
  const float step = crop.side / static_cast<float>(panel);
  for (int y = 0; y < panel; ++y) {
    const int iy = static_cast<int>(std::floor(crop.y + (static_cast<float>(y) + 0.5f) * step));
    for (int x = 0; x < panel; ++x) {
      const int ix = static_cast<int>(std::floor(crop.x + (static_cast<float>(x) + 0.5f) * step));
      std::uint8_t* o = out.pixel(x, y);
      if (ix < 0 || iy < 0 || ix >= ids.width || iy >= ids.height) {
        std::memcpy(o, kOutside.data(), 3);
        continue;
      }
      const std::uint8_t id = ids.at(ix, iy);
      if (id >= 1 && id <= kColourCount) std::memcpy(o, garment.albedo[id - 1u].data(), 3);
    }
  }
  return out;
}

void drawBox(RgbImage& panel, const SquareCrop& crop, float x, float y, float width, float height,
             Rgb colour) {
  const int size = panel.width();
  const Vec2f a = crop.toPanel(Vec2f(x, y), size), b = crop.toPanel(Vec2f(x + width, y + height), size);
  drawLine(panel, a, Vec2f(b.x(), a.y()), colour, 1.5f);
  drawLine(panel, Vec2f(b.x(), a.y()), b, colour, 1.5f);
  drawLine(panel, b, Vec2f(a.x(), b.y()), colour, 1.5f);
  drawLine(panel, Vec2f(a.x(), b.y()), a, colour, 1.5f);
}

HandTileRenderer::HandTileRenderer(const HandModel& model, const Garment& garment,
                                   const CameraIntrinsics& camera, int panel)
    : garment_(garment), overlay_(model, garment, camera), panel_(panel) {}

RgbImage HandTileRenderer::render(const TileFrame& f) {
  const TrackedPose& pose = *f.pose;
  const SquareCrop crop = handSquare(*f.truth, pose);

  RgbImage truth = cropPicture(f.image->view(), crop, panel_);
  drawSkeleton(truth, toPanel(*f.truth, crop, panel_), kTruthColour);
  drawLabel(truth, 4, 4, ("TRUTH " + std::to_string(f.index)).c_str(), kTruthColour, 2);

  RgbImage rendered = *f.image;
  if (pose.found) overlay_.draw(rendered, pose.pose);
  RgbImage estimate = cropPicture(rendered.view(), crop, panel_);
  char label[64];
  if (pose.found) {
    drawSkeleton(estimate, toPanel(pose.joints2, crop, panel_), kEstimateColour);
    std::snprintf(label, sizeof label, "EST %.1f MM", static_cast<double>(f.errorMm));
    drawLabel(estimate, 4, 4, label, kEstimateColour, 2);
  } else {
    drawLabel(estimate, 4, 4, "NO GLOVE", kLostColour, 2);
  }

  RgbImage ids = cropIds(f.classified, garment_, crop, panel_);
  if (!f.region.empty())
    drawBox(ids, crop, static_cast<float>(f.region.x0), static_cast<float>(f.region.y0),
            static_cast<float>(f.region.width()), static_cast<float>(f.region.height()), kRegionColour);
  if (pose.found) drawBox(ids, crop, pose.box.x, pose.box.y, pose.box.width, pose.box.height, kBoxColour);
  drawLabel(ids, 4, 4, "CLASSIFIED", kBoxColour, 2);

  RgbImage tile(tileWidth(), tileHeight());
  paste(tile, truth, 0);
  paste(tile, estimate, panel_ + kGap);
  paste(tile, ids, 2 * (panel_ + kGap));
  return tile;
}

}  // namespace chromocap::eval
