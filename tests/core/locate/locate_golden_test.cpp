// Bit-exactness across architectures and the no-allocation rule for the §5.1 locator and the
// background model. The golden hash was recorded on x86-64; the same test runs under qemu-user
// on aarch64 and armhf. Frames come from integer arithmetic only (locate_test_util.h).
#include "chromocap/background_model.h"
#include "chromocap/histogram_locator.h"

#include "locate_test_util.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"

#include <bit>
#include <cstring>
#include <utility>
#include <cstdint>

namespace chromocap {
namespace {

using testing::SplitMix;

constexpr int kW = 640, kH = 480;

class Fnv {
 public:
  void add(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) hash_ = (hash_ ^ ((v >> (8 * i)) & 0xFF)) * 0x100000001B3ull;
  }
  void addFloat(float f) { add(std::bit_cast<std::uint32_t>(f), 4); }
  void addResult(const LocatorResult& r) {
    add(r.found ? 1 : 0, 1);
    for (const float f : {r.centreX, r.centreY, r.side, r.uMax, r.confidence, r.spread, r.modeShare}) addFloat(f);
    add(static_cast<std::uint32_t>(r.windows), 4);
    for (const int v : {r.extent.x0, r.extent.y0, r.extent.x1, r.extent.y1}) add(static_cast<std::uint32_t>(v), 4);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

RgbImage randomScene(SplitMix& rng) {
  RgbImage img = testing::texturedFrame(kW, kH, rng);
  if (rng.below(4) != 0) {
    const int x = 60 + rng.below(520), y = 60 + rng.below(360);
    testing::fillRect(img, x - 60, y - 40, x + 60, y + 40, testing::kGlovePalette[static_cast<std::size_t>(rng.below(10))]);
  }
  const int cx = 100 + rng.below(440), cy = 100 + rng.below(280);
  (void)testing::drawGlove(img, cx, cy, 100 + rng.below(180), rng);
  testing::addNoise(img, rng, 5);
  return img;
}

TEST(LocateGolden, ResultsAreBitIdenticalEverywhere) {
  auto locator = HistogramLocator::create(HistogramLocatorConfig{}, kW, kH);
  auto background = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  ASSERT_TRUE(locator && background);
  SplitMix rng(2026);
  Fnv hash;
  Image<std::uint8_t> mask(kW, kH, 0);
  int found = 0;
  for (int i = 0; i < 8; ++i) {
    const RgbImage img = randomScene(rng);
    LocatorResult full, again, region;
    ASSERT_EQ(locator->locate(img.view(), ImageRegion::whole(kW, kH), full), 0);
    ASSERT_EQ(locator->locate(img.view(), ImageRegion::whole(kW, kH), again), 0);
    EXPECT_EQ(std::memcmp(&full, &again, sizeof full), 0) << "frame " << i;  // same result twice
    found += full.found;
    hash.addResult(full);
    const ImageRegion r{rng.below(200), rng.below(150), 300 + rng.below(340), 250 + rng.below(230)};
    ASSERT_EQ(locator->locate(img.view(), r, region), 0);
    hash.addResult(region);
    ASSERT_EQ(background->update(img.view(), classificationRegion(full, 1.0f, kW, kH)), 0);
    ASSERT_EQ(background->foreground(img.view(), ImageRegion::whole(kW, kH), mask.view()), 0);
    std::uint64_t foreground = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) foreground = foreground * 31 + mask.at(x, y);
    }
    hash.add(foreground, 8);
    ASSERT_EQ(locator->locate(img.view(), ImageRegion::whole(kW, kH), region, std::as_const(mask).view()), 0);
    hash.addResult(region);
  }
  EXPECT_GE(found, 6);
  // Session 9: a pixel frozen in the model's first update is now initialised from its own value
  // when first learnt (before, from a mean of 0), and is foreground until then.
  EXPECT_EQ(hash.value(), 0xc2926eaa0c6374aaull) << std::hex << "0x" << hash.value();
}

TEST(LocateFramePath, DoesNotAllocate) {
  const long atStart = testing::allocationCount();
  auto locator = HistogramLocator::create(HistogramLocatorConfig{}, kW, kH);  // set-up may allocate
  auto background = BackgroundModel::create(BackgroundModelConfig{}, kW, kH);
  ASSERT_TRUE(locator && background);
  EXPECT_GT(testing::allocationCount(), atStart) << "the counting hook is not installed";
  SplitMix rng(1);
  const RgbImage img = randomScene(rng);
  Image<std::uint8_t> mask(kW, kH, 1);
  LocatorResult full, around;

  const long before = testing::allocationCount();
  locator->locate(img.view(), ImageRegion::whole(kW, kH), full);
  const ImageRegion classify = classificationRegion(full, kDefaultRegionMargin, kW, kH);
  background->update(img.view(), classify);
  background->update(img.view(), classify);
  background->foreground(img.view(), searchRegionAround(classify, 1.5f, kW, kH), mask.view());
  locator->locate(img.view(), searchRegionAround(classify, 1.5f, kW, kH), around, std::as_const(mask).view());
  const long during = testing::allocationCount() - before;

  EXPECT_EQ(during, 0);
  EXPECT_TRUE(full.found);
  EXPECT_TRUE(around.found);
}

}  // namespace
}  // namespace chromocap
