// Glove pixels not connected to the predicted hand; contract and choices in the header.
#include "tracker/detached_cut.h"

#include "tracker/silhouette_gate.h"

#include <algorithm>

namespace chromocap::tracking {

DetachedCut::DetachedCut(int width, int height)
    : width_(width), height_(height), stamp_(width, height, 0), allowed_(width, height, 1),
      stack_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)),
      cutPixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {}

// allowed() back to all ones where the last call wrote it.
void DetachedCut::resetAllowed() {
  for (std::size_t i = 0; i < cutCount_; ++i) allowed_.data()[cutPixels_[i]] = 1;
  cutCount_ = 0;
  for (int y = masked_.y0; y < masked_.y1; ++y) std::fill_n(&allowed_.at(masked_.x0, y), masked_.width(), std::uint8_t{1});
  masked_ = {};
}

// A new stamp marks this call's kept pixels without clearing the image: after 65535 calls the
// stamps wrap and the image is cleared once.
std::uint16_t DetachedCut::nextStamp() {
  if (++stamp_value_ == 0) {
    std::fill_n(stamp_.data(), static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), std::uint16_t{0});
    stamp_value_ = 1;
  }
  return stamp_value_;
}

DetachedCutResult DetachedCut::apply(IdImageView ids, const ImageRegion& region, const SilhouetteGate& gate,
                                     int attachReach, float minExplained, ConstIdImageView foreground) {
  DetachedCutResult result;
  resetAllowed();
  if (!foreground.empty()) {  // the static camera's background is not the glove either
    masked_ = region.clippedTo(width_, height_);
    for (int y = masked_.y0; y < masked_.y1; ++y) {
      const std::uint8_t* fg = foreground.row(y);
      std::uint8_t* a = &allowed_.at(0, y);
      for (int x = masked_.x0; x < masked_.x1; ++x) a[x] = fg[x] != 0 ? 1 : 0;
    }
  }
  if (!gate.armed()) return result;
  // The gate has cleared every glove pixel outside its moved box; only that box is looked at.
  const ImageRegion r = ImageRegion{std::max(region.x0, gate.movedBox().x0), std::max(region.y0, gate.movedBox().y0),
                                    std::min(region.x1, gate.movedBox().x1), std::min(region.y1, gate.movedBox().y1)}
                            .clippedTo(width_, height_);
  if (r.empty()) return result;
  const std::uint16_t stamp = nextStamp();
  const int limit = SilhouetteGate::kUnitsPerPixel * attachReach, shift = gate.shiftX();
  // Seeds: glove pixels within attachReach of the moved prediction (most of the hand).
  int glove = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint8_t* row = ids.row(y);
    const std::uint16_t* d = gate.movedDistanceRow(y);
    std::uint16_t* k = &stamp_.at(0, y);
    for (int x = r.x0; x < r.x1; ++x) {
      if (row[x] == kBackground) continue;
      ++glove;
      if (d[x - shift] > limit) continue;
      k[x] = stamp;
      ++result.kept;
    }
  }
  // The other glove pixels connected to a seed (8-connected): each one next to a stamped pixel
  // starts a flood fill over the unstamped ones. A pixel passed over before its neighbour was
  // stamped is reached by that neighbour's fill.
  if (result.kept < glove) {
    const auto stamped = [&](int x, int y) {
      for (int v = std::max(y - 1, r.y0); v <= std::min(y + 1, r.y1 - 1); ++v) {
        const std::uint16_t* k = &stamp_.at(0, v);
        for (int u = std::max(x - 1, r.x0); u <= std::min(x + 1, r.x1 - 1); ++u)
          if (k[u] == stamp) return true;
      }
      return false;
    };
    for (int y = r.y0; y < r.y1; ++y) {
      const std::uint8_t* row = ids.row(y);
      for (int x = r.x0; x < r.x1; ++x) {
        if (row[x] == kBackground || stamp_.at(x, y) == stamp || !stamped(x, y)) continue;
        stamp_.at(x, y) = stamp;
        std::size_t top = 0;
        stack_[top++] = y * width_ + x;
        while (top > 0) {
          const std::int32_t i = stack_[--top];
          ++result.kept;
          const int px = i % width_, py = i / width_;
          for (int v = std::max(py - 1, r.y0); v <= std::min(py + 1, r.y1 - 1); ++v) {
            const std::uint8_t* nrow = ids.row(v);
            std::uint16_t* k = &stamp_.at(0, v);
            for (int u = std::max(px - 1, r.x0); u <= std::min(px + 1, r.x1 - 1); ++u) {
              if (k[u] == stamp || nrow[u] == kBackground) continue;
              k[u] = stamp;
              stack_[top++] = v * width_ + u;
            }
          }
        }
      }
    }
  }
  if (static_cast<float>(result.kept) < minExplained * static_cast<float>(gate.area())) return result;
  result.applied = true;
  if (result.kept == glove) return result;  // everything is connected: nothing to clear
  for (int y = r.y0; y < r.y1; ++y) {
    std::uint8_t* row = ids.row(y);
    const std::uint16_t* k = &stamp_.at(0, y);
    std::uint8_t* a = &allowed_.at(0, y);
    for (int x = r.x0; x < r.x1; ++x) {
      if (row[x] == kBackground || k[x] == stamp) continue;
      row[x] = kBackground;
      a[x] = 0;
      cutPixels_[cutCount_++] = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
      ++result.cut;
    }
  }
  return result;
}

}  // namespace chromocap::tracking
