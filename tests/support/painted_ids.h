// Id maps painted by hand for the silhouette gate's, the touch cut's and the connection test's
// tests: a flat "hand" and solid boxes of one colour id.
#pragma once

#include "chromocap/image.h"

#include <cstdint>

namespace chromocap::testing {

// A flat "hand" 56 x 90 px, its top-left at (x0, y0): a palm of four 14-px columns of colour ids
// 1..4 below four fingers of id 5, the fingers 2 px apart from the palm (a seam) and from each
// other, so each is its own component.
inline void paintHand(Image<std::uint8_t>& ids, int x0, int y0) {
  for (int y = y0 + 40; y < y0 + 90; ++y)
    for (int x = x0; x < x0 + 56; ++x) ids.at(x, y) = static_cast<std::uint8_t>(1 + (x - x0) / 14);
  for (int f = 0; f < 4; ++f)
    for (int y = y0; y < y0 + 38; ++y)
      for (int x = x0 + 14 * f + 2; x < x0 + 14 * f + 12; ++x) ids.at(x, y) = 5;
}

inline void paintBox(Image<std::uint8_t>& ids, const ImageRegion& r, std::uint8_t id) {
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) ids.at(x, y) = id;
}

}  // namespace chromocap::testing
