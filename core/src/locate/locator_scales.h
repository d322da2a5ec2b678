// Window scales of the histogram locator in whole cells (private to core/locate).
#pragma once

#include <algorithm>
#include <cmath>

namespace chromocap::locate {

inline constexpr std::size_t kMaxScales = 16;

// A window side of `fraction` of the frame height, rounded to whole cells (at least one).
inline int windowCells(float fraction, int height, int cellSize) {
  const long cells = std::lround(static_cast<double>(fraction) * height / cellSize);
  return static_cast<int>(std::max(cells, 1L));
}

}  // namespace chromocap::locate
