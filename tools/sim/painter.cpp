#include "sim/painter.h"

#include <algorithm>
#include <cmath>

namespace chromocap::sim {

namespace {

Vec2f toLocal(const Vec2f& centre, float angle, const Vec2f& p) {
  const float c = std::cos(angle), s = std::sin(angle);
  const Vec2f d = p - centre;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

struct PixelBox {
  int x0, y0, x1, y1;
};

// Pixels whose centre lies within `extent` of `centre`, clipped to the image.
PixelBox boxAround(const LinearImage& image, const Vec2f& lo, const Vec2f& hi) {
  return {std::max(0, static_cast<int>(std::floor(lo.x() - 1.0f))),
          std::max(0, static_cast<int>(std::floor(lo.y() - 1.0f))),
          std::min(image.width - 1, static_cast<int>(std::ceil(hi.x() + 1.0f))),
          std::min(image.height - 1, static_cast<int>(std::ceil(hi.y() + 1.0f)))};
}

template <typename Shape>
void paintShape(LinearImage& image, const Shape& shape, const PixelBox& box, const Vec3f& colour,
                Image<std::uint8_t>* mask) {
  for (int y = box.y0; y <= box.y1; ++y) {
    for (int x = box.x0; x <= box.x1; ++x) {
      const float d = signedDistance(shape, Vec2f(static_cast<float>(x), static_cast<float>(y)));
      const float coverage = std::clamp(0.5f - d, 0.0f, 1.0f);
      if (coverage <= 0.0f) continue;
      Vec3f& px = image.at(x, y);
      px += coverage * (colour - px);
      if (mask && coverage >= 0.5f) mask->at(x, y) = 1;
    }
  }
}

Vec2f extentOf(const Vec2f& half, float angle) {
  const float c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
  return {c * half.x() + s * half.y(), s * half.x() + c * half.y()};
}

}  // namespace

float signedDistance(const OrientedBox& s, const Vec2f& p) {
  const Vec2f q = toLocal(s.centre, s.angle, p).cwiseAbs() - s.half + Vec2f::Constant(s.cornerRadius);
  const float outside = q.cwiseMax(0.0f).norm();
  const float inside = std::min(std::max(q.x(), q.y()), 0.0f);
  return outside + inside - s.cornerRadius;
}

float signedDistance(const Ellipse& s, const Vec2f& p) {
  const Vec2f q = toLocal(s.centre, s.angle, p);
  const Vec2f n(q.x() / s.radii.x(), q.y() / s.radii.y());
  const float k = n.norm();
  if (k < 1e-6f) return -std::min(s.radii.x(), s.radii.y());
  // f(q) = |n| - 1 divided by its gradient's length: distance to first order.
  const Vec2f grad(n.x() / (k * s.radii.x()), n.y() / (k * s.radii.y()));
  return (k - 1.0f) / std::max(grad.norm(), 1e-6f);
}

float signedDistance(const Capsule& s, const Vec2f& p) {
  const Vec2f ab = s.b - s.a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0.0f ? std::clamp((p - s.a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (p - (s.a + t * ab)).norm() - s.radius;
}

float signedDistance(const Ring& s, const Vec2f& p) {
  return std::abs(signedDistance(s.ellipse, p)) - 0.5f * s.width;
}

void paint(LinearImage& image, const OrientedBox& s, const Vec3f& colour, Image<std::uint8_t>* mask) {
  const Vec2f e = extentOf(s.half, s.angle);
  paintShape(image, s, boxAround(image, s.centre - e, s.centre + e), colour, mask);
}

void paint(LinearImage& image, const Ellipse& s, const Vec3f& colour, Image<std::uint8_t>* mask) {
  const Vec2f e = extentOf(s.radii, s.angle);
  paintShape(image, s, boxAround(image, s.centre - e, s.centre + e), colour, mask);
}

void paint(LinearImage& image, const Capsule& s, const Vec3f& colour, Image<std::uint8_t>* mask) {
  const Vec2f r = Vec2f::Constant(s.radius);
  paintShape(image, s, boxAround(image, s.a.cwiseMin(s.b) - r, s.a.cwiseMax(s.b) + r), colour, mask);
}

void paint(LinearImage& image, const Ring& s, const Vec3f& colour, Image<std::uint8_t>* mask) {
  const Vec2f e = extentOf(s.ellipse.radii, s.ellipse.angle) + Vec2f::Constant(s.width);
  paintShape(image, s, boxAround(image, s.ellipse.centre - e, s.ellipse.centre + e), colour, mask);
}

}  // namespace chromocap::sim
