#include "body/body_mesh.h"

#include "chromocap/body_layout.h"
#include "chromocap/body_model.h"
#include "hand/tube_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace chromocap::body {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A closed tube along +y of the bone frame from y0 to y1 with a superelliptic cross-section
// of half-width hw(t) (x) and half-depth hd(t) (z), t = 0..1 along it, centred at x = cx(t),
// its ends rounded off. Returns the first new triangle.
template <typename HalfWidth, typename HalfDepth>
std::size_t tube(Mesh& mesh, int bone, float y0, float y1, int rings, int segments,
                 HalfWidth&& hw, HalfDepth&& hd, float exponent = 2.0f) {
  const auto ringT = [&](int i) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(rings); };
  return hand::appendTube(
      mesh, static_cast<std::uint8_t>(bone), rings, segments, Vec3f(0, y0, 0), Vec3f(0, y1, 0),
      [&](int i, int j) {
        const float t = ringT(i);
        // Straight sides, the last tenth at each end rounded off (a quarter ellipse).
        const float end = std::max(0.0f, std::fabs(2.0f * t - 1.0f) - 0.8f) / 0.2f;
        const float round = std::sqrt(std::max(0.0f, 1.0f - end * end));
        const float a = 2.0f * kPi * static_cast<float>(j) / static_cast<float>(segments);
        const float c = std::cos(a), s = std::sin(a);
        const float e = 2.0f / exponent;
        const float x = std::copysign(std::pow(std::fabs(c), e), c) * hw(t) * round;
        const float z = std::copysign(std::pow(std::fabs(s), e), s) * hd(t) * round;
        return Vec3f(x, y0 + t * (y1 - y0), z);
      });
}

Vec3f triangleCentre(const Mesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  return (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0f;
}

void hipsAndChest(Mesh& m, const BodyDimensions& d) {
  // Hips: pelvis to a little above the waist joint.
  const std::size_t hips = tube(
      m, body_bone::kHips, -90.0f, d.waistY + 15.0f, 8, 24, [](float) { return 150.0f; },
      [](float) { return 100.0f; }, 3.0f);
  for (std::size_t t = hips; t < m.triangles.size(); ++t) {
    const Vec3f c = triangleCentre(m, t);
    const bool front = c.z() >= 0.0f, right = c.x() < 0.0f;
    m.trianglePatch[t] = front ? (right ? body_patch::kWaistFrontRight : body_patch::kWaistFrontLeft)
                               : (right ? body_patch::kWaistBackRight : body_patch::kWaistBackLeft);
  }
  // Chest: from just below the waist to the neck, widening to the shoulders.
  const float top = d.neckY + 10.0f;
  const float shoulder = d.shoulderHalfWidth - 20.0f;
  const auto chestHalfWidth = [=](float t) { return 140.0f + (shoulder - 140.0f) * std::min(1.0f, t * 1.15f); };
  const std::size_t chest = tube(
      m, body_bone::kChest, -25.0f, top, 12, 28, chestHalfWidth,
      [](float t) { return 105.0f - 25.0f * t; }, 3.0f);
  for (std::size_t t = chest; t < m.triangles.size(); ++t) {
    const Vec3f c = triangleCentre(m, t);
    const float along = (c.y() + 25.0f) / (top + 25.0f);
    const bool front = c.z() >= 0.0f, right = c.x() < 0.0f;
    std::uint8_t p;
    if (along > 0.85f) {
      p = front ? body_patch::kCollarFront : body_patch::kCollarBack;
    } else if (std::fabs(c.x()) > 0.8f * chestHalfWidth(along)) {
      p = right ? body_patch::kRightSide : body_patch::kLeftSide;
    } else {
      p = front ? (right ? body_patch::kChestFrontRight : body_patch::kChestFrontLeft)
                : (right ? body_patch::kChestBackRight : body_patch::kChestBackLeft);
    }
    m.trianglePatch[t] = p;
  }
}

void head(Mesh& m) {
  // Neck and head in one tube: a neck of radius 48, then a head of radius 95 about y = 135.
  const float y0 = -30.0f, y1 = 235.0f;
  const auto radius = [=](float t) {
    const float y = y0 + t * (y1 - y0);
    const float dy = (y - 135.0f) / 100.0f;
    const float headR = dy < 1.0f ? 95.0f * std::sqrt(std::max(0.0f, 1.0f - dy * dy)) : 0.0f;
    return std::max(48.0f, headR);
  };
  tube(m, body_bone::kHead, y0, y1, 14, 18, radius, [=](float t) { return radius(t) * 1.05f; });
}

void arm(Mesh& m, const BodyDimensions& d, int a) {
  const std::size_t upper = tube(
      m, body_bone::upperArm(a), -d.upperArm - 15.0f, 50.0f, 10, 16,
      [](float t) { return 40.0f + 14.0f * t; }, [](float t) { return 40.0f + 14.0f * t; });
  for (std::size_t t = upper; t < m.triangles.size(); ++t) {
    const float y = triangleCentre(m, t).y();
    m.trianglePatch[t] = body_patch::arm(a, y > -0.4f * d.upperArm ? 0 : 1);
  }
  // Forearm and hand: the hand (skin) is a flat paddle 185 mm beyond the wrist.
  const float y0 = -d.forearm - 185.0f, y1 = 25.0f;
  const auto half = [=](float t, bool width) {
    const float y = y0 + t * (y1 - y0);
    if (y > -d.forearm) return 30.0f + 11.0f * (y + d.forearm) / d.forearm;
    return width ? 44.0f : 22.0f;  // the hand
  };
  const std::size_t fore = tube(
      m, body_bone::forearm(a), y0, y1, 14, 16, [=](float t) { return half(t, true); },
      [=](float t) { return half(t, false); });
  for (std::size_t t = fore; t < m.triangles.size(); ++t) {
    const float y = triangleCentre(m, t).y();
    m.trianglePatch[t] = y > -0.5f * d.forearm ? body_patch::arm(a, 2)
                         : y > -d.forearm      ? body_patch::arm(a, 3)
                                               : 0;
  }
}

}  // namespace

Mesh buildLocalBodyMesh(const BodyDimensions& d) {
  Mesh m;
  hipsAndChest(m, d);
  head(m);
  arm(m, d, 0);
  arm(m, d, 1);
  hand::computeVertexNormals(m);
  return m;
}

}  // namespace chromocap::body
