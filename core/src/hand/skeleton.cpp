#include "hand/skeleton.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>

namespace chromocap::hand {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

struct FingerProportions {
  float baseX, baseY;             // base joint, fractions of L (z = 0: the palm mid-plane)
  float len0, len1, len2;         // bone lengths, fractions of L
  float radiusBase, radiusTip;    // glove radius, fractions of L (linear along the finger)
  float abductionSign;
};

// Thumb first, then index .. little. The middle finger sums to exactly 1: 0.56 + 0.21 + 0.125 +
// 0.105. Positive abduction spreads away from the middle finger: rotation about +z moves a
// finger toward -x (ulnar), so the radial-going fingers get sign -1. The thumb's sign makes
// positive CMC abduction palmar (see hand_model.h).
constexpr std::array<FingerProportions, kFingerCount> kProportions = {{
    {0.085f, 0.115f, 0.250f, 0.170f, 0.140f, 0.062f, 0.040f, -1.0f},  // thumb (CMC)
    {0.110f, 0.545f, 0.195f, 0.120f, 0.100f, 0.047f, 0.036f, -1.0f},  // index
    {0.000f, 0.560f, 0.210f, 0.125f, 0.105f, 0.048f, 0.037f, -1.0f},  // middle
    {-0.100f, 0.540f, 0.200f, 0.120f, 0.100f, 0.045f, 0.035f, 1.0f},  // ring
    {-0.190f, 0.500f, 0.155f, 0.090f, 0.090f, 0.040f, 0.031f, 1.0f},  // little
}};

constexpr float kThumbSplay = 35.0f * kDeg;     // from +Y toward +X in the palm plane
constexpr float kThumbPronation = 60.0f * kDeg; // nail turned from dorsal toward lateral

Mat3f thumbRestFrame() {
  const Vec3f y(std::sin(kThumbSplay), std::cos(kThumbSplay), 0.0f);
  const Vec3f outward(std::cos(kThumbSplay), -std::sin(kThumbSplay), 0.0f);
  const Vec3f z = std::cos(kThumbPronation) * Vec3f::UnitZ() + std::sin(kThumbPronation) * outward;
  Mat3f r;
  r.col(0) = y.cross(z);
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

}  // namespace

std::array<FingerChain, kFingerCount> makeFingerChains(float handLength) {
  std::array<FingerChain, kFingerCount> chains{};
  for (int f = 0; f < kFingerCount; ++f) {
    const FingerProportions& p = kProportions[static_cast<std::size_t>(f)];
    FingerChain& c = chains[static_cast<std::size_t>(f)];
    c.base = Vec3f(p.baseX, p.baseY, 0.0f) * handLength;
    c.restFrame = f == 0 ? thumbRestFrame() : Mat3f::Identity();
    c.length = {p.len0 * handLength, p.len1 * handLength, p.len2 * handLength};
    const float total = p.len0 + p.len1 + p.len2;
    float along = 0.0f;
    for (int j = 0; j < 4; ++j) {
      const float t = along / total;
      c.radius[static_cast<std::size_t>(j)] =
          (p.radiusBase + t * (p.radiusTip - p.radiusBase)) * handLength;
      if (j < 3) along += j == 0 ? p.len0 : (j == 1 ? p.len1 : p.len2);
    }
    c.abductionSign = p.abductionSign;
  }
  return chains;
}

PalmShape makePalmShape(float handLength) {
  PalmShape s;
  s.yMin = -0.035f * handLength;
  s.yMax = 0.605f * handLength;
  s.centreXWrist = -0.005f * handLength;
  s.centreXKnuckles = -0.038f * handLength;
  s.halfWidthWrist = 0.15f * handLength;
  s.halfWidthKnuckles = 0.195f * handLength;
  s.halfThicknessWrist = 0.055f * handLength;
  s.halfThicknessKnuckles = 0.05f * handLength;
  s.halfThicknessMiddle = 0.064f * handLength;
  return s;
}

PalmPatchSplit makePalmPatchSplit(float handLength) {
  return {0.14f * handLength, 0.36f * handLength, -0.05f * handLength};
}

// Ranges of motion (degrees) after common clinical tables, kept a little generous so that the
// tracker's IK is not fighting the limit on real hands.
void makeJointLimits(std::array<float, kDofCount>& lower, std::array<float, kDofCount>& upper) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < dof::kFirstFinger; ++i) {
    lower[static_cast<std::size_t>(i)] = -inf;
    upper[static_cast<std::size_t>(i)] = inf;
  }
  struct Range { float lo, hi; };
  // Per finger: base flexion, base abduction, middle flexion, distal flexion.
  constexpr std::array<std::array<Range, 4>, kFingerCount> kRanges = {{
      {{{-25, 60}, {-15, 80}, {-15, 70}, {-20, 90}}},   // thumb: CMC flex, CMC abd, MCP, IP
      {{{-25, 95}, {-20, 25}, {-5, 115}, {-10, 90}}},   // index
      {{{-25, 95}, {-20, 20}, {-5, 115}, {-10, 90}}},   // middle
      {{{-25, 95}, {-20, 20}, {-5, 115}, {-10, 90}}},   // ring
      {{{-25, 95}, {-20, 35}, {-5, 115}, {-10, 90}}},   // little
  }};
  for (int f = 0; f < kFingerCount; ++f) {
    for (int j = 0; j < 4; ++j) {
      const Range r = kRanges[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)];
      lower[static_cast<std::size_t>(dof::finger(f, j))] = r.lo * kDeg;
      upper[static_cast<std::size_t>(dof::finger(f, j))] = r.hi * kDeg;
    }
  }
}

}  // namespace chromocap::hand
