#include "tracker/touch_cut.h"

#include <algorithm>
#include <cassert>
#include <string>

namespace chromocap::tracking {

TouchCut::TouchCut(int width, int height, const TouchCutParams& params)
    : width_(width),
      height_(height),
      params_(params),
      labels_(width, height, 0u),
      saved_(width, height, kBackground),
      stack_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {}

// Keeps the params_.candidates largest, largest first (insertion into a handful of slots).
void TouchCut::offer(std::uint32_t label, int pixels) {
  const auto n = static_cast<std::size_t>(params_.candidates);
  std::size_t at = std::min(static_cast<std::size_t>(count_), n);
  while (at > 0 && candidates_[at - 1].pixels < pixels) {
    if (at < n) candidates_[at] = candidates_[at - 1];
    --at;
  }
  if (at >= n) return;
  candidates_[at] = {label, pixels};
  count_ = std::min(count_ + 1, static_cast<int>(n));
}

int TouchCut::label(ConstIdImageView ids, const ImageRegion& box) {
  box_ = box.clippedTo(std::min(width_, ids.width), std::min(height_, ids.height));
  count_ = 0;
  int glove = 0;
  for (int y = box_.y0; y < box_.y1; ++y) {
    const std::uint8_t* row = ids.row(y);
    std::fill(&labels_.at(box_.x0, y), &labels_.at(0, y) + box_.x1, 0u);
    std::copy(row + box_.x0, row + box_.x1, &saved_.at(box_.x0, y));
    for (int x = box_.x0; x < box_.x1; ++x) glove += row[x] != kBackground;
  }
  if (params_.candidates == 0 || box_.empty()) return 0;
  const int minPixels = std::max(1, static_cast<int>(params_.minShare * static_cast<float>(glove)));
  std::uint32_t next = 0;
  for (int y = box_.y0; y < box_.y1; ++y) {
    for (int x = box_.x0; x < box_.x1; ++x) {
      const std::uint8_t id = ids.row(y)[x];
      if (id == kBackground || labels_.at(x, y) != 0) continue;
      // One component: flood fill over 4-neighbours of the same colour id.
      const std::uint32_t l = ++next;
      std::size_t top = 0;
      stack_[top++] = y * width_ + x;
      labels_.at(x, y) = l;
      int pixels = 0;
      bool border = false;
      while (top > 0) {
        const std::int32_t p = stack_[--top];
        const int px = p % width_, py = p / width_;
        ++pixels;
        border = border || px == box_.x0 || py == box_.y0 || px == box_.x1 - 1 || py == box_.y1 - 1;
        const auto visit = [&](int qx, int qy) {
          if (!box_.contains(qx, qy) || labels_.at(qx, qy) != 0 || ids.row(qy)[qx] != id) return;
          labels_.at(qx, qy) = l;
          stack_[top++] = qy * width_ + qx;
        };
        visit(px - 1, py);
        visit(px + 1, py);
        visit(px, py - 1);
        visit(px, py + 1);
      }
      if (border && pixels >= minPixels) offer(l, pixels);
    }
  }
  return count_;
}

void TouchCut::clear(IdImageView ids, int i) const {
  assert(i >= 0 && i < count_);
  const std::uint32_t l = candidates_[static_cast<std::size_t>(i)].label;
  for (int y = box_.y0; y < box_.y1; ++y) {
    std::uint8_t* row = ids.row(y);
    for (int x = box_.x0; x < box_.x1; ++x)
      if (labels_.at(x, y) == l) row[x] = kBackground;
  }
}

void TouchCut::restore(IdImageView ids) const {
  for (int y = box_.y0; y < box_.y1; ++y)
    std::copy(&saved_.at(box_.x0, y), &saved_.at(0, y) + box_.x1, ids.row(y) + box_.x0);
}

}  // namespace chromocap::tracking

namespace chromocap {

Status validateTouchCutParams(const TouchCutParams& p) {
  if (p.candidates < 0 || p.candidates > kMaxTouchCandidates)
    return Status::error("tracker.touch_cut.candidates: must be 0.." + std::to_string(kMaxTouchCandidates));
  if (p.rounds < 1 || p.rounds > 8) return Status::error("tracker.touch_cut.rounds: must be 1..8");
  if (!(p.minShare >= 0.0f && p.minShare <= 1.0f))
    return Status::error("tracker.touch_cut.min_share: must be 0..1");
  if (!(p.margin >= 0.0f && p.margin < 1.0f)) return Status::error("tracker.touch_cut.margin: must be in [0, 1)");
  return Status::ok();
}

}  // namespace chromocap
