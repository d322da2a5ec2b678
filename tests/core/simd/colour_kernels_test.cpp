// Every colour index kernel (core/simd/colour_kernels.h) against the scalar reference and
// against WhiteBalanceQ12::apply + colourLutIndex, bit for bit, on random pixels and random W
// (16-bit coefficients, with the extremes), at every length around the 16-pixel step.
#include "simd/colour_kernels.h"

#include "chromocap/colour_classifier.h"
#include "chromocap/white_balance.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

namespace chromocap {
namespace {

std::vector<simd::ColourKernel> kernels() {
  simd::ColourKernel k[3];
  const int n = simd::availableColourKernels(k);
  return {k, k + n};
}

// The classifiers' per-pixel rule, as it stood before the kernels.
std::uint16_t reference(const WhiteBalanceQ12& w, const std::uint8_t* rgb) {
  std::uint8_t balanced[3];
  w.apply(rgb, balanced);
  return static_cast<std::uint16_t>(colourLutIndex(balanced));
}

TEST(ColourKernels, EveryKernelMatchesTheWhiteBalanceAndTableIndexBitForBit) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> byte(0, 255), coefficient(-32768, 32767), near(-1500, 1500);
  std::vector<std::uint8_t> rgb(3 * 700);
  const std::vector<simd::ColourKernel> all = kernels();
  std::printf("colour kernels:");
  for (const auto& k : all) std::printf(" %s", k.name);
  std::printf(" (active %s)\n", simd::activeColourKernel().name);
  long checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    WhiteBalanceQ12 w;
    for (int i = 0; i < 9; ++i) {
      const bool diagonal = i % 4 == 0;
      // Mostly near-identity W (what the tracker sees), some anywhere in 16 bits, and the ends.
      w.m[static_cast<std::size_t>(i)] = trial % 3 == 0 ? coefficient(rng)
                                          : trial % 3 == 1 ? (diagonal ? 4096 : 0) + near(rng)
                                                           : (trial & 4 ? 32767 : -32768);
    }
    for (auto& v : rgb) v = static_cast<std::uint8_t>(byte(rng));
    ASSERT_TRUE(simd::colourKernelAccepts(w.m.data()));
    const std::size_t n = static_cast<std::size_t>(trial % 40) + (trial % 7 == 0 ? 600 : 0);
    std::vector<std::uint16_t> want(n + 1, 0xBEEF);
    for (std::size_t i = 0; i < n; ++i) want[i] = reference(w, rgb.data() + 3 * i);
    for (const auto& k : all) {
      std::vector<std::uint16_t> got(n + 1, 0xBEEF);  // the word past the end must stay
      k.fn(rgb.data(), n, w.m.data(), got.data());
      ASSERT_EQ(got, want) << k.name << " trial " << trial << " n " << n;
      checked += static_cast<long>(n);
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(ColourKernels, CoefficientsBeyondSixteenBitsTakeTheScalarKernel) {
  WhiteBalanceQ12 w;
  EXPECT_TRUE(simd::colourKernelAccepts(w.m.data()));
  w.m[4] = 32768;
  EXPECT_FALSE(simd::colourKernelAccepts(w.m.data()));
  EXPECT_EQ(simd::colourKernelFor(w.m.data()), &simd::colourIndexScalar);
  w.m[4] = 4096;
  w.m[2] = -32769;
  EXPECT_EQ(simd::colourKernelFor(w.m.data()), &simd::colourIndexScalar);
  const std::uint8_t px[3] = {200, 10, 255};
  std::uint16_t got = 0;
  simd::colourIndexScalar(px, 1, w.m.data(), &got);
  EXPECT_EQ(got, reference(w, px));
}

}  // namespace
}  // namespace chromocap
