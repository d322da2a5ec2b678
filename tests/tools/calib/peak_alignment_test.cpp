#include "chroma_histogram.h"
#include "peak_alignment.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include <vector>

namespace chromocap::calib {
namespace {

std::vector<Vec2f> ring() {
  std::vector<Vec2f> p;
  for (int k = 0; k < 10; ++k) {
    const float a = 2.0f * 3.14159265f * k / 10.0f + 0.1f * (k % 3);
    p.emplace_back(0.33f + 0.25f * std::cos(a), 0.33f + 0.22f * std::sin(a));
  }
  return p;
}

// Image peaks = an unknown affine map of seven of the model peaks (a shifted, sheared
// white balance, three colours not visible), shuffled, plus three background peaks.
TEST(PeakAlignment, FindsWhichImagePeakIsWhichColourAmongBackgroundPeaks) {
  const std::vector<Vec2f> model = ring();
  Affine2x3 truth;
  truth << 0.9f, 0.12f, 0.05f, -0.06f, 1.1f, -0.03f;
  const Eigen::Matrix2f l = truth.leftCols<2>();
  const Vec2f t = truth.col(2);
  std::vector<Vec2f> image;
  const std::vector<int> shown{4, 0, 9, 2, 7, 5, 1};
  for (int k : shown) image.push_back(l.inverse() * (model[static_cast<std::size_t>(k)] - t));
  image.emplace_back(0.36f, 0.34f);  // a grey desk
  image.emplace_back(0.45f, 0.35f);  // wood
  image.emplace_back(0.38f, 0.30f);
  Result<PeakAlignment> a = alignPeaks(image, model);
  ASSERT_TRUE(a) << a.message();
  EXPECT_EQ(a->matched, 7);
  for (std::size_t i = 0; i < shown.size(); ++i) {
    EXPECT_EQ(a->peakOfColour[static_cast<std::size_t>(shown[i])], static_cast<int>(i)) << "colour " << shown[i];
  }
  EXPECT_LT((a->affine - truth).norm(), 1e-3f);
}

// A mirrored ring fits its model almost as well; a white balance cannot mirror, so it is refused.
TEST(PeakAlignment, DoesNotAcceptAMirrorImage) {
  const std::vector<Vec2f> model = ring();
  std::vector<Vec2f> mirrored;
  for (const Vec2f& p : model) mirrored.emplace_back(p.y(), p.x());
  Result<PeakAlignment> a = alignPeaks(mirrored, model);
  ASSERT_TRUE(a);
  EXPECT_GT(a->affine.leftCols<2>().determinant(), 0.0f);
  Result<PeakAlignment> few = alignPeaks(std::span(mirrored).first(2), model);
  ASSERT_FALSE(few);
  EXPECT_NE(few.message().find("found 2"), std::string::npos);
}

TEST(ChromaHistogram, FindsOnePeakPerColourPatch) {
  RgbImage image(60, 20);
  const std::array<std::array<std::uint8_t, 3>, 3> colours{{{200, 20, 20}, {20, 180, 40}, {30, 40, 190}}};
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 60; ++x)
      for (int c = 0; c < 3; ++c) image.pixel(x, y)[c] = static_cast<std::uint8_t>(colours[static_cast<std::size_t>(x / 20)][static_cast<std::size_t>(c)] + (x * 7 + y * 3) % 5);
  const ChromaHistogram h(image.view(), ImageRegion::whole(60, 20), 90);
  EXPECT_EQ(h.counted(), 1200);
  const std::vector<ChromaPeak> peaks = h.peaks();
  ASSERT_EQ(peaks.size(), 3u);
  for (const auto& c : colours) {
    const Vec2f want = chromaOf(Vec3f(c[0], c[1], c[2]));
    float best = 1;
    for (const ChromaPeak& p : peaks) best = std::min(best, (p.chroma - want).norm());
    EXPECT_LT(best, 0.02f);  // two bins
  }
}

}  // namespace
}  // namespace chromocap::calib
