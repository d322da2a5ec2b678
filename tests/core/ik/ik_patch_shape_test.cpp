// §4.3 patch shape: the ellipse of a patch's pixels on synthetic patches whose moments are known
// in closed form, and its axis ends with their signs paired.
#include "chromocap/ik_patch_shape.h"

#include "chromocap/rasterizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace chromocap {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Fills the pixels (integer centres) inside the ellipse of semi-axes a, b, the a-axis at
// `angle`, centred at c, with `id`.
void fillEllipse(Image<std::uint8_t>& img, std::uint8_t id, Vec2f c, float a, float b, float angle) {
  const float ca = std::cos(angle), sa = std::sin(angle);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const Vec2f d = Vec2f(static_cast<float>(x), static_cast<float>(y)) - c;
      const float u = ca * d.x() + sa * d.y(), v = -sa * d.x() + ca * d.y();
      if ((u * u) / (a * a) + (v * v) / (b * b) <= 1.0f) img.at(x, y) = id;
    }
}

float axisAngleDeg(Vec2f a, Vec2f b) {  // between two axes, sign ignored
  return std::acos(std::min(1.0f, std::abs(a.dot(b)))) * 180.0f / kPi;
}

// A uniform elliptical disc of semi-axes a, b has variance a²/4 and b²/4 along its axes.
TEST(IkPatchShape, EllipseOfAFilledEllipseIsItsAnalyticMoments) {
  Image<std::uint8_t> ids(200, 160, kBackground);
  const Vec2f c3(70.3f, 60.6f), c7(140.2f, 100.4f);
  fillEllipse(ids, 3, c3, 40.0f, 12.0f, 30.0f * kPi / 180.0f);
  fillEllipse(ids, 7, c7, 20.0f, 19.0f, -1.0f);  // nearly a disc
  std::array<PatchEllipse, kPatchCount> e{};
  computePatchEllipses(ids.view(), ImageRegion::whole(200, 160), e);
  const PatchEllipse& p = e[2];
  EXPECT_NEAR(static_cast<float>(p.count), kPi * 40.0f * 12.0f, 0.02f * kPi * 40.0f * 12.0f);
  // The pixel sampling of the boundary moves the centroid of ~1500 pixels by a tenth of a pixel;
  // the pixels' own mean is exactly computeIdCentroids'.
  EXPECT_LT((p.centroid - c3).norm(), 0.15f);
  std::array<Vec2f, kPatchCount> centroid{};
  std::array<std::uint32_t, kPatchCount> count{};
  computeIdCentroids(ids.view(), kPatchCount, centroid, count);
  EXPECT_LT((p.centroid - centroid[2]).norm(), 1e-4f);
  EXPECT_EQ(p.count, count[2]);
  EXPECT_NEAR(p.sigma[0], 20.0f, 0.2f);
  EXPECT_NEAR(p.sigma[1], 6.0f, 0.1f);
  EXPECT_LT(axisAngleDeg(p.axis[0], Vec2f(std::cos(kPi / 6), std::sin(kPi / 6))), 0.3f);
  EXPECT_NEAR(p.axis[0].dot(p.axis[1]), 0.0f, 1e-6f);
  EXPECT_NEAR(p.axis[0].norm(), 1.0f, 1e-6f);
  EXPECT_NEAR(p.roundness(), 0.09f, 0.01f);
  EXPECT_GT(e[6].roundness(), 0.85f);
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (i == 2 || i == 6) continue;
    EXPECT_EQ(e[i].count, 0u) << "patch " << i + 1;
  }
}

// Only the region's pixels count, and the result is in the image's coordinates.
TEST(IkPatchShape, RegionPixelsOnlyInImageCoordinates) {
  Image<std::uint8_t> ids(200, 160, kBackground);
  fillEllipse(ids, 5, Vec2f(60.0f, 50.0f), 30.0f, 8.0f, 0.0f);
  fillEllipse(ids, 9, Vec2f(150.0f, 120.0f), 30.0f, 8.0f, kPi / 2);
  std::array<PatchEllipse, kPatchCount> whole{}, part{};
  computePatchEllipses(ids.view(), ImageRegion::whole(200, 160), whole);
  computePatchEllipses(ids.view(), ImageRegion{100, 80, 200, 160}, part);
  EXPECT_EQ(part[4].count, 0u);
  EXPECT_EQ(part[8].count, whole[8].count);
  EXPECT_LT((part[8].centroid - whole[8].centroid).norm(), 1e-4f);
  EXPECT_LT((part[8].centroid - Vec2f(150.0f, 120.0f)).norm(), 0.15f);
  EXPECT_NEAR(part[8].sigma[0], whole[8].sigma[0], 1e-4f);
  EXPECT_LT(axisAngleDeg(part[8].axis[0], Vec2f::UnitY()), 0.3f);
}

// The ends lie sigma along each axis; an ellipse turned by 170° against its reference (its axes
// flipped) still pairs end for end with it.
TEST(IkPatchShape, AxisEndsPairEndForEndWithTheReference) {
  PatchEllipse e;
  e.centroid = Vec2f(10.0f, 20.0f);
  e.axis = {Vec2f(1.0f, 0.0f), Vec2f(0.0f, 1.0f)};
  e.sigma = {8.0f, 2.0f};
  const std::array<Vec2f, 4> own = axisEnds(e, e);
  EXPECT_LT((own[0] - Vec2f(18.0f, 20.0f)).norm(), 1e-6f);
  EXPECT_LT((own[1] - Vec2f(2.0f, 20.0f)).norm(), 1e-6f);
  EXPECT_LT((own[2] - Vec2f(10.0f, 22.0f)).norm(), 1e-6f);
  EXPECT_LT((own[3] - Vec2f(10.0f, 18.0f)).norm(), 1e-6f);
  PatchEllipse turned = e;
  const float a = 170.0f * kPi / 180.0f;
  turned.axis = {Vec2f(std::cos(a), std::sin(a)), Vec2f(-std::sin(a), std::cos(a))};
  const std::array<Vec2f, 4> paired = axisEnds(turned, e);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_LT((paired[k] - own[k]).norm(), 0.2f * e.sigma[k / 2]) << "end " << k;
}

}  // namespace
}  // namespace chromocap
