// §5.1 chrominance bins; contract in chroma_bins.h.
#include "locate/chroma_bins.h"

#include <algorithm>
#include <array>
#include <cassert>

namespace chromocap::locate {
namespace {

constexpr std::array<std::array<std::int8_t, kChromaBinsPerAxis>, kChromaBinsPerAxis> makeCompact() {
  std::array<std::array<std::int8_t, kChromaBinsPerAxis>, kChromaBinsPerAxis> index{};
  int next = 0;
  for (int i = 0; i < kChromaBinsPerAxis; ++i) {
    for (int j = 0; j < kChromaBinsPerAxis; ++j) {
      index[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
          static_cast<std::int8_t>(i + j <= kChromaBinsPerAxis ? next++ : -1);
    }
  }
  return index;
}
constexpr auto kCompact = makeCompact();
static_assert(kCompact[9][1] == kChromaBins - 1, "64 reachable bins");

}  // namespace

int compactBin(int i, int j) { return kCompact[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; }

std::uint8_t chromaBin(int r, int g, int b, int minIntensitySum, int clipLevel) {
  const int sum = r + g + b;
  if (sum < minIntensitySum || sum == 0) return kNonColourful;
  if (r >= clipLevel && g >= clipLevel && b >= clipLevel) return kNonColourful;
  // floor(10 r / sum) is 10 only for pure red; r' + g' <= 1 keeps (i, j) reachable.
  const int i = std::min(kChromaBinsPerAxis * r / sum, kChromaBinsPerAxis - 1);
  const int j = std::min(kChromaBinsPerAxis * g / sum, kChromaBinsPerAxis - 1);
  const int bin = compactBin(i, j);
  assert(bin >= 0);
  return static_cast<std::uint8_t>(bin);
}

void fillBinTable(std::span<std::uint8_t> table, int minIntensitySum, int clipLevel) {
  assert(table.size() == static_cast<std::size_t>(kRgbTableSize));
  constexpr int kLevels = 1 << kRgbBits, kStep = 1 << (8 - kRgbBits);
  for (int r = 0; r < kLevels; ++r) {
    for (int g = 0; g < kLevels; ++g) {
      for (int b = 0; b < kLevels; ++b) {
        table[static_cast<std::size_t>((r << (2 * kRgbBits)) | (g << kRgbBits) | b)] =
            chromaBin(r * kStep + kStep / 2, g * kStep + kStep / 2, b * kStep + kStep / 2, minIntensitySum, clipLevel);
      }
    }
  }
}

}  // namespace chromocap::locate
