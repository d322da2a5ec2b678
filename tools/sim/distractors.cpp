// Distractors and occluders (scene_2d.h).
#include "sim/random.h"
#include "sim/scene_2d.h"

#include <algorithm>
#include <cmath>

namespace chromocap::sim {

namespace {

constexpr int kSpotsPerObject = 24;
constexpr float kClearance = 12.0f;  // pixels kept free between a distractor and the hand

Vec2f rotate(const Vec2f& v, float angle) {
  const float c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

Distractors::Distractors(int width, int height, std::uint64_t seed, std::span<const Vec3f> palette,
                         DistractorPlacement placement)
    : width_(width), height_(height), placement_(placement) {
  Rng rng(mixSeed(seed, 0xD157));
  const float h = static_cast<float>(height), w = static_cast<float>(width);
  cubeHalf_ = rng.uniform(0.065f, 0.085f) * h;
  padHalf_ = Vec2f(rng.uniform(0.16f, 0.2f) * w, rng.uniform(0.12f, 0.15f) * h);
  const std::array<float, 2> radius{cubeHalf_ * 1.42f, padHalf_.norm()};
  for (int o = 0; o < 2; ++o) {
    const float r = std::min(radius[static_cast<std::size_t>(o)], 0.45f * std::min(w, h));
    for (int i = 0; i < kSpotsPerObject; ++i) {
      spots_[static_cast<std::size_t>(o)].push_back(
          {Vec2f(rng.uniform(r, w - r), rng.uniform(r, h - r)), rng.uniform(-0.5f, 0.5f)});
    }
  }
  const auto pick = [&]() {
    return palette.empty() ? hsvToLinear(static_cast<float>(rng.uniform()), 0.9f, 0.85f)
                           : palette[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(palette.size()) - 1))];
  };
  for (auto& s : stickers_) s = pick();
  const int stripes = rng.uniformInt(5, 7);
  for (int i = 0; i < stripes; ++i) {
    Vec3f colour = pick();
    for (int retry = 0; retry < 8 && !stripes_.empty() && colour == stripes_.back(); ++retry) colour = pick();
    stripes_.push_back(colour);
  }
}

PixelRect Distractors::boundsAt(int object, const Spot& spot) const {
  const Vec2f half = object == 0 ? Vec2f::Constant(cubeHalf_) : padHalf_;
  const float c = std::abs(std::cos(spot.angle)), s = std::abs(std::sin(spot.angle));
  const Vec2f e(c * half.x() + s * half.y(), s * half.x() + c * half.y());
  return {spot.centre.x() - e.x(), spot.centre.y() - e.y(), spot.centre.x() + e.x(), spot.centre.y() + e.y()};
}

// The first of the object's spots (in the seed's order) that misses `keepOut`, else the one that
// overlaps it least; the cube also keeps off the mousepad.
std::size_t Distractors::spotClearOf(int object, const PixelRect& keepOut, const PixelRect& mousepad) const {
  const auto& spots = spots_[static_cast<std::size_t>(object)];
  std::size_t best = 0;
  float bestOverlap = 1e30f;
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const PixelRect r = boundsAt(object, spots[i]);
    float overlap = keepOut.empty() ? 0.0f : r.overlapArea(keepOut);
    if (object == 0) overlap += 0.5f * r.overlapArea(mousepad);
    if (overlap < bestOverlap) bestOverlap = overlap, best = i;
    if (overlap <= 0.0f) break;
  }
  return best;
}

std::array<PixelRect, 2> Distractors::paint(LinearImage& reflectance, const PixelRect& avoid,
                                            Image<std::uint8_t>* mask) {
  std::array<PixelRect, 2> placed{};
  const PixelRect keepOut = avoid.empty() ? avoid : avoid.grown(kClearance);
  const bool choose = placement_ == DistractorPlacement::kFollowHand || !placed_;
  for (int o = 1; o >= 0; --o) {  // the large mousepad first: it is the harder one to fit
    const auto k = static_cast<std::size_t>(o);
    if (choose) chosen_[k] = spotClearOf(o, keepOut, placed[1]);
    const Spot& spot = spots_[k][chosen_[k]];
    placed[k] = boundsAt(o, spot);
    if (o == 1) {
      paintMousepad(reflectance, spot, mask);
    } else {
      paintCube(reflectance, spot, mask);
    }
  }
  placed_ = true;
  return placed;
}

void Distractors::paintCube(LinearImage& image, const Spot& spot, Image<std::uint8_t>* mask) const {
  sim::paint(image, OrientedBox{spot.centre, Vec2f::Constant(cubeHalf_), spot.angle, cubeHalf_ * 0.08f},
             Vec3f::Constant(0.012f), mask);
  const float cell = 2.0f * cubeHalf_ / 3.0f;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const Vec2f at = spot.centre + rotate(Vec2f((i - 1) * cell, (j - 1) * cell), spot.angle);
      sim::paint(image, OrientedBox{at, Vec2f::Constant(cell * 0.42f), spot.angle, cell * 0.08f},
                 stickers_[static_cast<std::size_t>(3 * j + i)], mask);
    }
  }
}

void Distractors::paintMousepad(LinearImage& image, const Spot& spot, Image<std::uint8_t>* mask) const {
  sim::paint(image, OrientedBox{spot.centre, padHalf_, spot.angle, 8.0f}, Vec3f::Constant(0.03f), mask);
  const auto n = static_cast<float>(stripes_.size());
  const float stripe = 2.0f * (padHalf_.x() - 4.0f) / n;
  for (std::size_t i = 0; i < stripes_.size(); ++i) {
    const float offset = -padHalf_.x() + 4.0f + stripe * (static_cast<float>(i) + 0.5f);
    const Vec2f at = spot.centre + rotate(Vec2f(offset, 0.0f), spot.angle);
    sim::paint(image, OrientedBox{at, Vec2f(stripe * 0.5f, padHalf_.y() - 4.0f), spot.angle, 0.0f}, stripes_[i],
               mask);
  }
}

void paintOccluders(LinearImage& radiance, Image<std::uint8_t>& mask, int count,
                    const PixelRect& hand, std::uint64_t seed, const Vec3f& irradiance) {
  if (hand.empty()) return;
  const Vec2f centre(0.5f * (hand.x0 + hand.x1), 0.5f * (hand.y0 + hand.y1));
  const Vec2f size(hand.x1 - hand.x0, hand.y1 - hand.y0);
  const float scale = std::max(size.norm(), 20.0f);
  for (int k = 0; k < count; ++k) {
    Rng rng(mixSeed(seed, 0x0CC0 + static_cast<std::uint64_t>(k)));
    const Vec2f at = centre + Vec2f(rng.uniform(-0.35f, 0.35f) * size.x(), rng.uniform(-0.35f, 0.35f) * size.y());
    const float angle = rng.uniform(-3.1416f, 3.1416f);
    const Vec3f colour = hsvToLinear(static_cast<float>(rng.uniform()), rng.uniform(0.0f, 0.2f), rng.uniform(0.15f, 0.85f));
    if (k % 2 == 0) {  // a pen across the hand
      const Vec2f half = rotate(Vec2f(0.45f * scale, 0.0f), angle);
      paint(radiance, Capsule{at - half, at + half, std::max(2.5f, 0.025f * scale)}, colour.cwiseProduct(irradiance), &mask);
    } else {  // a mug, body and handle
      const Vec2f body(0.16f * scale, 0.2f * scale);
      paint(radiance, OrientedBox{at, body, 0.0f, 0.03f * scale}, colour.cwiseProduct(irradiance), &mask);
      const float side = rng.uniform() < 0.5 ? -1.0f : 1.0f;
      paint(radiance, Ring{Ellipse{at + Vec2f(side * body.x(), 0.0f), Vec2f(0.08f, 0.1f) * scale, 0.0f}, 0.03f * scale},
            colour.cwiseProduct(irradiance), &mask);
    }
  }
}

}  // namespace chromocap::sim
