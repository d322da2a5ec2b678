// The flat world around the glove: procedural backgrounds, glove-coloured distractors
// (§5.1, Figure 5-3: a Rubik's cube and a colourful mousepad) and occluders in front of the
// hand. Everything is drawn as 2-D shapes, deterministically from a seed.
#pragma once

#include "sim/painter.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace chromocap::sim {

enum class BackgroundKind {
  Plain,      // uniform grey-brown
  Desk,       // low-saturation wood or grey desk, a keyboard-like block, sheets of paper
  Clutter,    // many unsaturated rectangles and ellipses of varied brightness
  Colourful,  // Clutter plus some saturated objects
};

// An axis-aligned rectangle in pixels (x0 <= x1, y0 <= y1); empty when x1 < x0.
struct PixelRect {
  float x0 = 0.0f, y0 = 0.0f, x1 = -1.0f, y1 = -1.0f;
  bool empty() const { return x1 < x0 || y1 < y0; }
  PixelRect grown(float m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
  float overlapArea(const PixelRect& o) const;
};

// Reflectance (linear, 0..1) of the static background.
LinearImage makeBackground(BackgroundKind kind, int width, int height, std::uint64_t seed);

// Where the distractors lie from frame to frame.
enum class DistractorPlacement {
  // Placed once, on the first frame painted, at the first spots (in the seed's order) clear of
  // that frame's hand, and left there: a desk. The hand may then move over or against them.
  kStatic,
  // Placed anew every frame at the first spots clear of that frame's hand: an object moves only
  // when the hand comes near, so it can jump to a spot against a moving hand between two frames
  // (no desk does that). The simulator's behaviour before issue 8's clutter work.
  kFollowHand,
};

// A cube with 3x3 stickers and a striped mousepad in the given (linear) palette. Their sizes and
// candidate spots are fixed by the seed; `placement` says when a spot is chosen.
class Distractors {
 public:
  // The simulators pass SimulationConfig::distractorPlacement (kStatic unless asked), through
  // ImageFormation, for one hand and for two.
  Distractors(int width, int height, std::uint64_t seed, std::span<const Vec3f> palette,
              DistractorPlacement placement = DistractorPlacement::kFollowHand);
  // Paints onto a reflectance image, marking covered pixels in `mask` when given; returns the
  // rectangles used (cube, then mousepad). `avoid`: the hand's bounds in this frame.
  std::array<PixelRect, 2> paint(LinearImage& reflectance, const PixelRect& avoid,
                                 Image<std::uint8_t>* mask = nullptr);

 private:
  struct Spot {
    Vec2f centre;
    float angle;
  };
  PixelRect boundsAt(int object, const Spot& spot) const;
  std::size_t spotClearOf(int object, const PixelRect& keepOut, const PixelRect& mousepad) const;
  void paintCube(LinearImage& image, const Spot& spot, Image<std::uint8_t>* mask) const;
  void paintMousepad(LinearImage& image, const Spot& spot, Image<std::uint8_t>* mask) const;

  int width_, height_;
  DistractorPlacement placement_;
  bool placed_ = false;                // kStatic: spots_ chosen (on the first paint)
  std::array<std::size_t, 2> chosen_{};  // the spot of each object (cube, mousepad)
  float cubeHalf_;
  Vec2f padHalf_;
  std::array<std::vector<Spot>, 2> spots_;
  std::array<Vec3f, 9> stickers_{};
  std::vector<Vec3f> stripes_;
};

// Paints `count` occluders (alternately a pen and a mug) in front of the hand whose image
// bounds are `hand`, with radiance reflectance * irradiance, and marks covered pixels in `mask`.
// Their placement relative to the hand is fixed by the seed (they move with the hand).
void paintOccluders(LinearImage& radiance, Image<std::uint8_t>& mask, int count,
                    const PixelRect& hand, std::uint64_t seed, const Vec3f& irradiance);

// HSV (h in turns, s and v in 0..1) to linear RGB through the sRGB curve.
Vec3f hsvToLinear(float h, float s, float v);

}  // namespace chromocap::sim
