// Hausdorff-like distance in fixed point; contract in tiny_distance.h.
#include "chromocap/tiny_distance.h"

#include "vision/fixed_point.h"

#include <array>
#include <cstdint>

namespace chromocap {
namespace {

constexpr std::uint32_t roundedSqrtQ8(std::uint32_t s) {
  // round(256 sqrt(s)) = round(sqrt(65536 s)); with r = floor(sqrt(m)), round up iff
  // m >= (r + 1/2)^2 = r^2 + r + 1/4, i.e. m - r^2 > r in integers.
  const std::uint64_t m = std::uint64_t{s} << (2 * kTinyDistanceFractionBits);
  const std::uint64_t r = vision::isqrt(m);
  return static_cast<std::uint32_t>(m - r * r > r ? r + 1 : r);
}

constexpr std::array<std::uint16_t, kDistanceCapSquared + 1> kSqrtTable = [] {
  std::array<std::uint16_t, kDistanceCapSquared + 1> t{};
  for (std::uint32_t s = 0; s < t.size(); ++s) t[s] = static_cast<std::uint16_t>(roundedSqrtQ8(s));
  return t;
}();
static_assert(kSqrtTable[kDistanceCapSquared] == kDistanceCap * kTinyDistanceOne);
static_assert(kSqrtTable[2] == 362);  // 256 sqrt(2) = 362.04

}  // namespace

std::uint32_t sqrtQ8(std::uint16_t squared) {
  return kSqrtTable[squared <= kDistanceCapSquared ? squared : kDistanceCapSquared];
}

std::uint32_t tinyDivergence(const TinyImage& a, const TinyDistanceField& fieldOfB) {
  // Sum <= 1600 pixels * 20 px * 256 = 8.2e6: no overflow.
  std::uint32_t sum = 0, count = 0;
  for (int i = 0; i < kTinyPixels; ++i) {
    const std::uint8_t id = a.ids[static_cast<std::size_t>(i)];
    if (id == kBackground || id > kColourCount) continue;
    sum += kSqrtTable[fieldOfB.squared[static_cast<std::size_t>((id - 1) * kTinyPixels + i)]];
    ++count;
  }
  return count == 0 ? 0u : (sum + count / 2) / count;
}

std::uint32_t tinyDistance(const TinyImage& a, const TinyDistanceField& fa, const TinyImage& b,
                           const TinyDistanceField& fb) {
  return tinyDivergence(a, fb) + tinyDivergence(b, fa);
}

std::uint32_t tinyL2Distance(const TinyImage& a, const TinyImage& b) {
  std::uint32_t differ = 0;
  for (int i = 0; i < kTinyPixels; ++i) {
    differ += a.ids[static_cast<std::size_t>(i)] != b.ids[static_cast<std::size_t>(i)] ? 1u : 0u;
  }
  return differ * kTinyDistanceOne;
}

}  // namespace chromocap
