// §5.1 chrominance bins: (r, g, b) / (r + g + b) as the point (r', g') of the unit triangle on a
// 10 x 10 grid, of which the 64 bins with i + j <= 10 can be reached (private to core/locate).
#pragma once

#include "chromocap/histogram_locator.h"

#include <cstdint>
#include <span>

namespace chromocap::locate {

inline constexpr int kRgbBits = 5;  // the bin table is over RGB quantised to 32 levels a channel
inline constexpr int kRgbTableSize = 1 << (3 * kRgbBits);
inline constexpr std::uint8_t kNonColourful = kChromaBins;  // dark, clipped or masked out

// The stored index of grid bin (i, j) (i from r', j from g'), or -1 where i + j > 10.
int compactBin(int i, int j);

// The bin of an exact 8-bit pixel, or kNonColourful when r + g + b < minIntensitySum or every
// channel is >= clipLevel. Integer arithmetic only.
std::uint8_t chromaBin(int r, int g, int b, int minIntensitySum, int clipLevel);

// Fills `table` (kRgbTableSize entries, index (r >> 3) << 10 | (g >> 3) << 5 | b >> 3) with
// chromaBin of each quantisation cell's representative value 8q + 4.
void fillBinTable(std::span<std::uint8_t> table, int minIntensitySum, int clipLevel);

inline std::size_t rgbIndex(const std::uint8_t* p) {
  constexpr int kShift = 8 - kRgbBits;
  return (static_cast<std::size_t>(p[0] >> kShift) << (2 * kRgbBits)) |
         (static_cast<std::size_t>(p[1] >> kShift) << kRgbBits) | static_cast<std::size_t>(p[2] >> kShift);
}

}  // namespace chromocap::locate
