#include "hand/glove_mesh.h"

#include "chromocap/patch_layout.h"
#include "hand/skeleton.h"
#include "hand/tube_mesh.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace chromocap::hand {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Resolution: ~300 triangles per phalanx, ~1600 for the palm, ~5900 in all: enough for
// hand-like silhouettes and patch boundaries at 640x480, cheap enough to rasterize per frame.
constexpr int kFingerSegments = 14;
constexpr int kCapRings = 4;
constexpr int kBodyRings = 3;
constexpr int kPalmSegments = 36;
constexpr int kPalmRings = 22;
constexpr float kFingerFlatness = 0.85f;  // thickness / width of a finger cross-section

float signedPow(float w, float e) { return std::copysign(std::pow(std::abs(w), e), w); }

struct RingProfile {
  float y;
  float radius;
};

// Profile of a tapered capsule along local +y: a hemispherical cap of radius r0 around the
// root joint, a straight taper to radius r1 at yEnd, a hemispherical cap around yEnd.
std::vector<RingProfile> capsuleProfile(float r0, float r1, float yEnd) {
  std::vector<RingProfile> rings;
  for (int k = 1; k <= kCapRings; ++k) {
    const float a = 0.5f * kPi * static_cast<float>(k) / kCapRings;
    rings.push_back({-r0 * std::cos(a), r0 * std::sin(a)});
  }
  for (int m = 1; m <= kBodyRings; ++m) {
    const float t = static_cast<float>(m) / (kBodyRings + 1);
    rings.push_back({t * yEnd, r0 + t * (r1 - r0)});
  }
  for (int k = kCapRings; k >= 1; --k) {
    const float a = 0.5f * kPi * static_cast<float>(k) / kCapRings;
    rings.push_back({yEnd + r1 * std::cos(a), r1 * std::sin(a)});
  }
  return rings;
}

// Which patch a phalanx triangle belongs to, from its centroid's position along the bone.
std::uint8_t phalanxPatch(int finger, int segment, float y, float length) {
  // The tip patch reaches down over the outer part of the middle phalanx (thumb: the outer
  // half of its proximal phalanx), as the patches of Figure 3-7 do.
  const float tipFrom = finger == 0 ? 0.5f : 0.45f;
  const bool tip = segment == 2 || (segment == 1 && y >= tipFrom * length);
  return tip ? patch::fingerTip(finger) : patch::fingerProximal(finger);
}

void appendPhalanx(Mesh& mesh, const FingerChain& chain, int finger, int segment,
                   const Eigen::Isometry3f& rest) {
  const auto s = static_cast<std::size_t>(segment);
  const float length = chain.length[s];
  const float r0 = chain.radius[s];
  const float r1 = chain.radius[s + 1];
  // The distal capsule ends exactly at the fingertip; the others cap around the next joint.
  const float yEnd = segment == 2 ? length - r1 : length;
  const std::vector<RingProfile> profile = capsuleProfile(r0, r1, yEnd);
  const std::size_t firstVertex = mesh.vertices.size();
  const std::size_t firstTriangle = appendTube(
      mesh, static_cast<std::uint8_t>(fingerBone(finger, segment)),
      static_cast<int>(profile.size()), kFingerSegments, Vec3f(0, -r0, 0), Vec3f(0, yEnd + r1, 0),
      [&](int i, int j) {
        const float v = 2.0f * kPi * static_cast<float>(j) / kFingerSegments;
        const RingProfile& p = profile[static_cast<std::size_t>(i)];
        return Vec3f(p.radius * std::cos(v), p.y, kFingerFlatness * p.radius * std::sin(v));
      });
  for (std::size_t t = firstTriangle; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const float y = (mesh.vertices[tri[0]].y() + mesh.vertices[tri[1]].y() +
                     mesh.vertices[tri[2]].y()) / 3.0f;
    mesh.trianglePatch[t] = phalanxPatch(finger, segment, y, length);
  }
  for (std::size_t v = firstVertex; v < mesh.vertices.size(); ++v) {
    mesh.vertices[v] = rest * mesh.vertices[v];
  }
}

std::uint8_t palmPatch(const Vec3f& c, const PalmPatchSplit& split) {
  const bool back = c.z() > 0.0f;
  if (c.y() < split.wristBandY) return back ? patch::kBackWrist : patch::kPalmWrist;
  const bool distal = c.y() >= split.rowY;
  const bool radial = c.x() >= split.columnX;
  if (back) {
    if (distal) return radial ? patch::kBackRadialDistal : patch::kBackUlnarDistal;
    return radial ? patch::kBackRadialProximal : patch::kBackUlnarProximal;
  }
  if (distal) return radial ? patch::kPalmRadialDistal : patch::kPalmUlnarDistal;
  return radial ? patch::kPalmRadialProximal : patch::kPalmUlnarProximal;
}

// The palm: a lofted superellipsoid. Latitude s = sin(u) runs from the wrist to the knuckles;
// the profile factor c = (1 - |s|^5)^(1/5) keeps the ends blunt (superellipse exponent 0.4),
// and each cross-section is a rounded rectangle (superellipse exponent 0.5).
void appendPalm(Mesh& mesh, float handLength) {
  const PalmShape p = makePalmShape(handLength);
  const float yMid = 0.5f * (p.yMin + p.yMax);
  const float halfHeight = 0.5f * (p.yMax - p.yMin);
  const auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
  const auto centreX = [&](float t) { return lerp(p.centreXWrist, p.centreXKnuckles, t); };
  const auto thickness = [&](float t) {
    // Quadratic through the wrist, the middle bulge and the knuckles.
    const float a = p.halfThicknessWrist, m = p.halfThicknessMiddle, b = p.halfThicknessKnuckles;
    return a * (1 - t) * (1 - 2 * t) + 4 * m * t * (1 - t) + b * t * (2 * t - 1);
  };
  const std::size_t firstTriangle = appendTube(
      mesh, static_cast<std::uint8_t>(kPalmBone), kPalmRings, kPalmSegments,
      Vec3f(centreX(0.0f), p.yMin, 0.0f), Vec3f(centreX(1.0f), p.yMax, 0.0f), [&](int i, int j) {
        const float u = kPi * (static_cast<float>(i + 1) / (kPalmRings + 1) - 0.5f);
        const float s = std::sin(u);
        const float c = std::pow(1.0f - std::pow(std::abs(s), 5.0f), 0.2f);
        const float y = yMid + halfHeight * s;
        const float t = (y - p.yMin) / (p.yMax - p.yMin);
        const float v = 2.0f * kPi * static_cast<float>(j) / kPalmSegments;
        const float halfWidth = lerp(p.halfWidthWrist, p.halfWidthKnuckles, t);
        return Vec3f(centreX(t) + halfWidth * c * signedPow(std::cos(v), 0.5f), y,
                     thickness(t) * c * signedPow(std::sin(v), 0.5f));
      });
  const PalmPatchSplit split = makePalmPatchSplit(handLength);
  for (std::size_t t = firstTriangle; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3f c =
        (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0f;
    mesh.trianglePatch[t] = palmPatch(c, split);
  }
}

}  // namespace

Mesh buildGloveMesh(float handLength, const std::array<FingerChain, kFingerCount>& fingers,
                    const std::array<Eigen::Isometry3f, kBoneCount>& restBones) {
  Mesh mesh;
  appendPalm(mesh, handLength);
  for (int f = 0; f < kFingerCount; ++f) {
    for (int s = 0; s < 3; ++s) {
      appendPhalanx(mesh, fingers[static_cast<std::size_t>(f)], f, s,
                    restBones[static_cast<std::size_t>(fingerBone(f, s))]);
    }
  }
  computeVertexNormals(mesh);
  return mesh;
}

void computeVertexNormals(Mesh& mesh) {
  mesh.normals.assign(mesh.vertices.size(), Vec3f::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3f n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                        .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);  // |n| = 2 * area
    for (std::uint32_t v : t) mesh.normals[v] += n;
  }
  for (Vec3f& n : mesh.normals) n.normalize();
}

}  // namespace chromocap::hand
