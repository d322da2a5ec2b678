// Bit-exactness across architectures: checksums of crop, tiny image, distance field and
// distances over a fixed pseudo-random set. The constants were recorded on x86-64; the same
// test runs under qemu-user on aarch64 and armhf, where any difference in rounding, overflow
// or evaluation order shows up as a different checksum. Inputs are generated with integer
// arithmetic only (no libm, no float), so they are identical everywhere by construction.
#include "chromocap/distance_field.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/tiny_distance.h"
#include "chromocap/tiny_normalise.h"

#include "vision_test_util.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

namespace chromocap {
namespace {

using testing::SplitMix;

class Fnv {
 public:
  void add(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) {
      hash_ = (hash_ ^ ((v >> (8 * i)) & 0xFF)) * 0x100000001B3ull;
    }
  }
  void addFloat(float f) { add(std::bit_cast<std::uint32_t>(f), 4); }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

// An axis-aligned "hand" of integer rectangles at a random place and size, with speckle.
Image<std::uint8_t> randomFrame(SplitMix& rng) {
  Image<std::uint8_t> img(320, 240);
  const int s = 16 + rng.below(60);
  const int cx = rng.below(320), cy = rng.below(240);
  testing::fillRect(img, cx - s / 2, cy - s / 2, cx, cy + s / 2, 1);
  testing::fillRect(img, cx, cy - s / 2, cx + s / 2, cy + s / 2, 2);
  for (int f = 0; f < 4; ++f) {
    const int x = cx - s / 2 + f * s / 4, len = s / 4 + rng.below(s);
    testing::fillRect(img, x + 1, cy - s / 2 - len, x + s / 4 - 1, cy - s / 2, static_cast<std::uint8_t>(5 + f));
  }
  testing::fillRect(img, cx - s / 2 - rng.below(s / 2 + 1) - 2, cy, cx - s / 2, cy + s / 6 + 2, 9);
  for (int i = 0; i < 200; ++i) {  // separate statements: argument order is unspecified
    const int x = rng.below(320);
    const int y = rng.below(240);
    img.at(x, y) = static_cast<std::uint8_t>(rng.below(kColourCount + 1));
  }
  return img;
}

TEST(VisionGolden, CropAndTinyImagesAreBitIdenticalEverywhere) {
  SplitMix rng(2024);
  Fnv hash;
  int found = 0;
  for (int i = 0; i < 60; ++i) {
    const Image<std::uint8_t> frame = randomFrame(rng);
    Crop crop;
    const bool ok = meanShiftCrop(frame.view(), MeanShiftParams{}, crop);
    hash.add(ok ? 1 : 0, 1);
    if (!ok) continue;
    ++found;
    hash.addFloat(crop.centreX);
    hash.addFloat(crop.centreY);
    hash.addFloat(crop.halfSize);
    TinyImage tiny;
    normaliseToTiny(frame.view(), crop, tiny);
    for (const std::uint8_t id : tiny.ids) hash.add(id, 1);
    // A crop not produced by meanShiftCrop: fractional centre and size.
    normaliseToTiny(frame.view(), Crop{crop.centreX + 0.37f, crop.centreY - 1.61f, crop.halfSize * 1.13f}, tiny);
    for (const std::uint8_t id : tiny.ids) hash.add(id, 1);
  }
  EXPECT_GT(found, 50);
  EXPECT_EQ(hash.value(), 0x982be066c69bf37eull) << std::hex << hash.value();
}

TEST(VisionGolden, DistanceFieldsAndDistancesAreBitIdenticalEverywhere) {
  SplitMix rng(7);
  std::vector<TinyImage> images;
  for (int i = 0; i < 120; ++i) {
    images.push_back(i % 3 == 2 ? testing::sparseTiny(rng, 1 + rng.below(30))
                                : testing::randomTiny(rng, rng.below(30)));
  }
  std::vector<TinyDistanceField> fields(images.size());
  Fnv fieldHash, distanceHash;
  for (std::size_t i = 0; i < images.size(); ++i) {
    computeDistanceField(images[i], fields[i]);
    for (const std::uint16_t v : fields[i].squared) fieldHash.add(v, 2);
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    for (std::size_t j = 0; j < images.size(); j += 7) {
      distanceHash.add(tinyDistance(images[i], fields[i], images[j], fields[j]), 4);
      distanceHash.add(tinyL2Distance(images[i], images[j]), 4);
    }
  }
  EXPECT_EQ(fieldHash.value(), 0x60ee952626ace639ull) << std::hex << fieldHash.value();
  EXPECT_EQ(distanceHash.value(), 0xb724454cf98178edull) << std::hex << distanceHash.value();
}

}  // namespace
}  // namespace chromocap
