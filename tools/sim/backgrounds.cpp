// Procedural backgrounds (scene_2d.h). Low saturation everywhere except the Colourful kind, so
// that colour classification is challenged by brightness and texture first, colour second.
#include "sim/colour_space.h"
#include "sim/random.h"
#include "sim/scene_2d.h"

#include <algorithm>
#include <cmath>

namespace chromocap::sim {

namespace {

constexpr float kPi = 3.14159265f;

// A grey of sRGB value `v` with a small tint: chroma stays well below the glove's.
Vec3f mutedColour(Rng& rng, float v) {
  const float h = static_cast<float>(rng.uniform());
  return hsvToLinear(h, rng.uniform(0.0f, 0.18f), v);
}

void paintDesk(LinearImage& img, Rng& rng) {
  const float w = static_cast<float>(img.width), h = static_cast<float>(img.height);
  const bool wood = rng.uniform() < 0.6;
  const Vec3f base = wood ? hsvToLinear(rng.uniform(0.07f, 0.1f), rng.uniform(0.25f, 0.32f), rng.uniform(0.5f, 0.62f))
                          : hsvToLinear(0.6f, 0.04f, rng.uniform(0.42f, 0.55f));
  const float freq = rng.uniform(0.08f, 0.14f), warp = rng.uniform(2.0f, 5.0f), phase = rng.uniform(0.0f, 6.28f);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const float fx = static_cast<float>(x), fy = static_cast<float>(y);
      // Wood grain: stripes along x, warped slowly; grey desks get only a faint sheen.
      const float grain = std::sin(fy * freq + warp * std::sin(fx * 0.012f + phase) + 0.5f * std::sin(fx * 0.05f));
      const float sheen = 1.0f - 0.25f * std::abs(fx / w - 0.5f) - 0.15f * (fy / h);
      img.at(x, y) = base * (sheen * (1.0f + (wood ? 0.07f : 0.015f) * grain));
    }
  }
  // Sheets of paper.
  const int sheets = rng.uniformInt(1, 2);
  for (int i = 0; i < sheets; ++i) {
    const float s = rng.uniform(0.18f, 0.25f) * h;
    OrientedBox paper{{rng.uniform(0.1f, 0.9f) * w, rng.uniform(0.15f, 0.85f) * h}, {s * 0.77f, s}, rng.uniform(-0.6f, 0.6f), 1.0f};
    paint(img, paper, hsvToLinear(0.15f, 0.03f, rng.uniform(0.86f, 0.94f)));
  }
  // A keyboard-like block near one edge: a dark body with a grid of slightly lighter keys.
  const float kw = rng.uniform(0.45f, 0.6f) * w, kh = kw * 0.32f;
  const Vec2f centre(rng.uniform(0.35f, 0.65f) * w, rng.uniform() < 0.5 ? h - 0.45f * kh : 0.45f * kh);
  const float angle = rng.uniform(-0.08f, 0.08f);
  paint(img, OrientedBox{centre, {kw / 2, kh / 2}, angle, 6.0f}, hsvToLinear(0.6f, 0.05f, 0.22f));
  const float c = std::cos(angle), s = std::sin(angle), pitch = kw / 15.0f;
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 14; ++k) {
      const Vec2f local((k - 6.5f) * pitch, (r - 1.5f) * pitch * 1.05f);
      const Vec2f at = centre + Vec2f(c * local.x() - s * local.y(), s * local.x() + c * local.y());
      paint(img, OrientedBox{at, Vec2f::Constant(pitch * 0.4f), angle, 2.0f}, hsvToLinear(0.6f, 0.04f, 0.32f));
    }
  }
}

void paintClutter(LinearImage& img, Rng& rng) {
  const float w = static_cast<float>(img.width), h = static_cast<float>(img.height);
  const Vec3f top = mutedColour(rng, rng.uniform(0.35f, 0.6f)), bottom = mutedColour(rng, rng.uniform(0.35f, 0.6f));
  for (int y = 0; y < img.height; ++y) {
    const float t = static_cast<float>(y) / h;
    for (int x = 0; x < img.width; ++x) img.at(x, y) = (1.0f - t) * top + t * bottom;
  }
  const int shapes = rng.uniformInt(35, 60);
  for (int i = 0; i < shapes; ++i) {
    const Vec2f centre(rng.uniform(-0.05f, 1.05f) * w, rng.uniform(-0.05f, 1.05f) * h);
    const Vec2f half(rng.uniform(0.02f, 0.16f) * w, rng.uniform(0.02f, 0.16f) * h);
    const Vec3f colour = mutedColour(rng, rng.uniform(0.08f, 0.95f));
    const float angle = rng.uniform(-kPi, kPi);
    if (rng.uniform() < 0.55) {
      paint(img, OrientedBox{centre, half, angle, rng.uniform(0.0f, std::min(half.x(), half.y()) * 0.5f)}, colour);
    } else {
      paint(img, Ellipse{centre, half, angle}, colour);
    }
  }
}

void paintSaturatedObjects(LinearImage& img, Rng& rng) {
  const float w = static_cast<float>(img.width), h = static_cast<float>(img.height);
  const int count = rng.uniformInt(6, 10);
  for (int i = 0; i < count; ++i) {
    const Vec2f centre(rng.uniform(0.0f, 1.0f) * w, rng.uniform(0.0f, 1.0f) * h);
    const Vec2f half(rng.uniform(0.02f, 0.08f) * w, rng.uniform(0.02f, 0.08f) * h);
    const Vec3f colour = hsvToLinear(static_cast<float>(rng.uniform()), rng.uniform(0.75f, 1.0f), rng.uniform(0.6f, 0.95f));
    if (rng.uniform() < 0.5) {
      paint(img, OrientedBox{centre, half, rng.uniform(-kPi, kPi), 3.0f}, colour);
    } else {
      paint(img, Ellipse{centre, half, rng.uniform(-kPi, kPi)}, colour);
    }
  }
}

}  // namespace

float PixelRect::overlapArea(const PixelRect& o) const {
  const float w = std::min(x1, o.x1) - std::max(x0, o.x0);
  const float h = std::min(y1, o.y1) - std::max(y0, o.y0);
  return w > 0.0f && h > 0.0f ? w * h : 0.0f;
}

Vec3f hsvToLinear(float h, float s, float v) {
  h = (h - std::floor(h)) * 6.0f;
  const int sector = std::min(static_cast<int>(h), 5);
  const float f = h - static_cast<float>(sector);
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  Vec3f rgb;
  switch (sector) {
    case 0: rgb = {v, t, p}; break;
    case 1: rgb = {q, v, p}; break;
    case 2: rgb = {p, v, t}; break;
    case 3: rgb = {p, q, v}; break;
    case 4: rgb = {t, p, v}; break;
    default: rgb = {v, p, q}; break;
  }
  return {srgbToLinear(rgb.x()), srgbToLinear(rgb.y()), srgbToLinear(rgb.z())};
}

LinearImage makeBackground(BackgroundKind kind, int width, int height, std::uint64_t seed) {
  Rng rng(mixSeed(seed, 0xB6));
  LinearImage img(width, height);
  switch (kind) {
    case BackgroundKind::Plain:
      std::fill(img.pixels.begin(), img.pixels.end(), hsvToLinear(0.08f, 0.15f, 0.5f));
      break;
    case BackgroundKind::Desk: paintDesk(img, rng); break;
    case BackgroundKind::Clutter: paintClutter(img, rng); break;
    case BackgroundKind::Colourful:
      paintClutter(img, rng);
      paintSaturatedObjects(img, rng);
      break;
  }
  return img;
}

}  // namespace chromocap::sim
