#include "overlay.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace chromocap::eval {

namespace {

void putPixel(RgbImage& image, int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) return;
  std::memcpy(image.pixel(x, y), c.data(), 3);
}

}  // namespace

void drawDisc(RgbImage& image, Vec2f centre, float radius, Rgb c) {
  const int r = static_cast<int>(std::ceil(radius));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= radius * radius)
        putPixel(image, static_cast<int>(std::lround(centre.x())) + dx,
                 static_cast<int>(std::lround(centre.y())) + dy, c);
}

void drawLine(RgbImage& image, Vec2f a, Vec2f b, Rgb c, float width) {
  const float length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length * 2.0f)));
  if (steps > 10000) return;  // a wild estimate far off screen
  for (int i = 0; i <= steps; ++i)
    drawDisc(image, a + (b - a) * (static_cast<float>(i) / steps), 0.5f * width, c);
}

namespace {

// 5x7 glyphs, one byte per row, bit 4 = leftmost column.
struct Glyph { char c; std::uint8_t rows[7]; };
constexpr Glyph kGlyphs[] = {
    {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},
    {'2', {14, 17, 1, 2, 4, 8, 31}},     {'3', {30, 1, 1, 14, 1, 1, 30}},
    {'4', {2, 6, 10, 18, 31, 2, 2}},     {'5', {31, 16, 30, 1, 1, 17, 14}},
    {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},
    {'8', {14, 17, 17, 14, 17, 17, 14}}, {'9', {14, 17, 17, 15, 1, 2, 12}},
    {'.', {0, 0, 0, 0, 0, 12, 12}},      {'-', {0, 0, 0, 31, 0, 0, 0}},
    {':', {0, 12, 12, 0, 12, 12, 0}},    {'/', {1, 1, 2, 4, 8, 16, 16}},
    {'A', {14, 17, 17, 31, 17, 17, 17}}, {'B', {30, 17, 17, 30, 17, 17, 30}},
    {'C', {14, 17, 16, 16, 16, 17, 14}}, {'D', {30, 17, 17, 17, 17, 17, 30}},
    {'E', {31, 16, 16, 30, 16, 16, 31}}, {'F', {31, 16, 16, 30, 16, 16, 16}},
    {'G', {14, 17, 16, 23, 17, 17, 15}}, {'H', {17, 17, 17, 31, 17, 17, 17}},
    {'I', {14, 4, 4, 4, 4, 4, 14}},      {'J', {7, 2, 2, 2, 2, 18, 12}},
    {'K', {17, 18, 20, 24, 20, 18, 17}}, {'L', {16, 16, 16, 16, 16, 16, 31}},
    {'M', {17, 27, 21, 21, 17, 17, 17}}, {'N', {17, 17, 25, 21, 19, 17, 17}},
    {'O', {14, 17, 17, 17, 17, 17, 14}}, {'P', {30, 17, 17, 30, 16, 16, 16}},
    {'Q', {14, 17, 17, 17, 21, 18, 13}}, {'R', {30, 17, 17, 30, 20, 18, 17}},
    {'S', {15, 16, 16, 14, 1, 1, 30}},   {'T', {31, 4, 4, 4, 4, 4, 4}},
    {'U', {17, 17, 17, 17, 17, 17, 14}}, {'V', {17, 17, 17, 17, 17, 10, 4}},
    {'W', {17, 17, 17, 21, 21, 21, 10}}, {'X', {17, 17, 10, 4, 10, 17, 17}},
    {'Y', {17, 17, 10, 4, 4, 4, 4}},     {'Z', {31, 1, 2, 4, 8, 16, 31}},
};

const Glyph* findGlyph(char c) {
  const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& g : kGlyphs)
    if (g.c == upper) return &g;
  return nullptr;
}

}  // namespace

void drawSkeleton(RgbImage& image, const Joints2& joints, Rgb colour) {
  for (int f = 0; f < kFingerCount; ++f) {
    Vec2f previous = joints[0];
    for (int s = 0; s < 4; ++s) {
      const Vec2f next = joints[static_cast<std::size_t>(1 + 4 * f + s)];
      drawLine(image, previous, next, colour);
      previous = next;
    }
  }
  for (const Vec2f& j : joints) drawDisc(image, j, 2.5f, colour);
}

HandOverlay::HandOverlay(const HandModel& model, const Garment& garment,
                         const CameraIntrinsics& camera)
    : model_(model),
      garment_(garment),
      camera_(camera),
      rasterizer_(camera.width, camera.height, static_cast<int>(model.mesh().vertices.size())),
      patchIds_(camera.width, camera.height) {}

void HandOverlay::draw(RgbImage& image, const HandPose& pose, float opacity) {
  model_.pose(pose, posed_);
  RenderTargets targets;
  targets.patchIds = patchIds_.view();
  if (rasterizer_.render(model_.mesh(), posed_, camera_, targets) != RenderStatus::kOk) return;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const std::uint8_t patch = patchIds_.at(x, y);
      if (patch == kBackground) continue;
      const auto& albedo = garment_.albedo[garment_.patchColour[patch - 1u] - 1u];
      std::uint8_t* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(std::lround(p[c] * (1.0f - opacity) + albedo[static_cast<std::size_t>(c)] * opacity));
    }
  }
}

void pasteShrunk(RgbImage& strip, const RgbImage& tile, int x0, int y0, int shrink) {
  for (int y = 0; y < tile.height() / shrink; ++y) {
    for (int x = 0; x < tile.width() / shrink; ++x) {
      if (x0 + x >= strip.width() || y0 + y >= strip.height()) continue;
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < shrink; ++dy)
        for (int dx = 0; dx < shrink; ++dx) {
          const std::uint8_t* p = tile.view().pixel(x * shrink + dx, y * shrink + dy);
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      std::uint8_t* out = strip.pixel(x0 + x, y0 + y);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(sum[c] / (shrink * shrink));
    }
  }
}

void drawLabel(RgbImage& image, int x, int y, const char* text, Rgb colour, int scale) {
  for (int i = 0; text[i] != '\0'; ++i) {
    const Glyph* g = findGlyph(text[i]);
    if (g != nullptr)
      for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 5; ++col)
          if (g->rows[row] & (16 >> col))
            for (int sy = 0; sy < scale; ++sy)
              for (int sx = 0; sx < scale; ++sx)
                putPixel(image, x + (i * 6 + col) * scale + sx, y + row * scale + sy, colour);
  }
}

}  // namespace chromocap::eval
