// 2-D shapes for the simulator's backgrounds, distractors and occluders, painted with
// anti-aliased edges (coverage from a signed distance) into a linear-light RGB image.
// §5.1 / Figure 5-3: the scene around the glove is flat enough to be drawn in 2-D.
#pragma once

#include "chromocap/image.h"
#include "chromocap/types.h"

#include <cstddef>
#include <vector>

namespace chromocap::sim {

// Linear-light RGB, values nominally in [0, 1] (reflectance or radiance, per use).
struct LinearImage {
  LinearImage() = default;
  LinearImage(int w, int h, const Vec3f& fill = Vec3f::Zero())
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  Vec3f& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const Vec3f& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }

  int width = 0;
  int height = 0;
  std::vector<Vec3f> pixels;
};

// A rectangle of half extents `half` rotated by `angle` (radians) about its centre, with
// rounded corners of radius `cornerRadius` (<= min(half)).
struct OrientedBox {
  Vec2f centre = Vec2f::Zero();
  Vec2f half = Vec2f::Ones();
  float angle = 0.0f;
  float cornerRadius = 0.0f;
};
struct Ellipse {
  Vec2f centre = Vec2f::Zero();
  Vec2f radii = Vec2f::Ones();
  float angle = 0.0f;
};
// A thick segment with round caps (a pen, a cable).
struct Capsule {
  Vec2f a = Vec2f::Zero();
  Vec2f b = Vec2f::Zero();
  float radius = 1.0f;
};
// An elliptical ring of the given stroke width (a mug handle).
struct Ring {
  Ellipse ellipse;
  float width = 1.0f;
};

// Signed distances in pixels, negative inside. The ellipse's is the usual first-order
// approximation, exact on the axes and good to a fraction of a pixel at the edge.
float signedDistance(const OrientedBox& s, const Vec2f& p);
float signedDistance(const Ellipse& s, const Vec2f& p);
float signedDistance(const Capsule& s, const Vec2f& p);
float signedDistance(const Ring& s, const Vec2f& p);

// Blends `colour` over `image` with the shape's pixel coverage. When `mask` is given (same size
// as the image), pixels more than half covered are set to 1 in it.
void paint(LinearImage& image, const OrientedBox& s, const Vec3f& colour, Image<std::uint8_t>* mask = nullptr);
void paint(LinearImage& image, const Ellipse& s, const Vec3f& colour, Image<std::uint8_t>* mask = nullptr);
void paint(LinearImage& image, const Capsule& s, const Vec3f& colour, Image<std::uint8_t>* mask = nullptr);
void paint(LinearImage& image, const Ring& s, const Vec3f& colour, Image<std::uint8_t>* mask = nullptr);

}  // namespace chromocap::sim
