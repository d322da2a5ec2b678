// 3x3 two-thirds majority filter on id maps; see denoiseIds in colour_classifier.h.
#include "chromocap/colour_classifier.h"

#include <algorithm>
#include <cassert>

namespace chromocap {

void denoiseIds(ConstIdImageView in, IdImageView out) {
  assert(out.width == in.width && out.height == in.height);
  for (int y = 0; y < in.height; ++y) {
    const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, in.height - 1);
    for (int x = 0; x < in.width; ++x) {
      const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, in.width - 1);
      // Boyer-Moore vote: the only id that can hold a strict majority (so also the only one
      // that can hold two thirds), then count it.
      std::uint8_t candidate = 0;
      int balance = 0;
      for (int v = y0; v <= y1; ++v) {
        for (int u = x0; u <= x1; ++u) {
          const std::uint8_t id = in.at(u, v);
          if (balance == 0) candidate = id;
          balance += id == candidate ? 1 : -1;
        }
      }
      int votes = 0;
      for (int v = y0; v <= y1; ++v) {
        for (int u = x0; u <= x1; ++u) votes += in.at(u, v) == candidate ? 1 : 0;
      }
      const int voters = (y1 - y0 + 1) * (x1 - x0 + 1);
      out.at(x, y) = 3 * votes >= 2 * voters ? candidate : in.at(x, y);
    }
  }
}

}  // namespace chromocap
