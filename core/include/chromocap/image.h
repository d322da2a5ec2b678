// Non-owning image views and a small owning buffer. Views let the core read frames that the
// platform owns (a V4L2 mmap buffer, a decoded JPEG) without copies.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace chromocap {

// A 2-D view of pixels of type T; `stride` counts elements of T between rows.
template <typename T>
struct ImageView {
  T* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;

  T* row(int y) const { return data + static_cast<std::ptrdiff_t>(y) * stride; }
  T& at(int x, int y) const { return row(y)[x]; }
  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
  // A writable view reads as a read-only one.
  operator ImageView<const T>() const
    requires(!std::is_const_v<T>)
  {
    return {data, width, height, stride};
  }
};

using IdImageView = ImageView<std::uint8_t>;             // per-pixel patch or colour id
using ConstIdImageView = ImageView<const std::uint8_t>;

// Interleaved 8-bit RGB; `stride` is in bytes (>= 3 * width).
struct RgbImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;

  const std::uint8_t* row(int y) const { return data + static_cast<std::ptrdiff_t>(y) * stride; }
  const std::uint8_t* pixel(int x, int y) const { return row(y) + 3 * x; }
  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
};

// An axis-aligned pixel rectangle [x0, x1) x [y0, y1): the part of a frame a stage works on
// (the tracker's region of interest around the glove).
struct ImageRegion {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  static ImageRegion whole(int width, int height) { return {0, 0, width, height}; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  // The intersection with [0, width) x [0, height).
  ImageRegion clippedTo(int width, int height) const {
    return {std::max(x0, 0), std::max(y0, 0), std::min(x1, width), std::min(y1, height)};
  }
  friend bool operator==(const ImageRegion&, const ImageRegion&) = default;
};

// The part of `view` inside `region` (which must lie within the view); pixel (0, 0) of the
// result is (region.x0, region.y0) of the view.
template <typename T>
ImageView<T> subView(const ImageView<T>& view, const ImageRegion& region) {
  return {view.data + static_cast<std::ptrdiff_t>(region.y0) * view.stride + region.x0,
          region.width(), region.height(), view.stride};
}
inline RgbImageView subView(const RgbImageView& view, const ImageRegion& region) {
  return {view.pixel(region.x0, region.y0), region.width(), region.height(), view.stride};
}

// An owning image, allocated once (at start-up) and reused every frame.
template <typename T>
class Image {
 public:
  Image() = default;
  Image(int width, int height, T fill = T{})
      : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height, fill) {}

  int width() const { return width_; }
  int height() const { return height_; }
  T* data() { return pixels_.data(); }
  const T* data() const { return pixels_.data(); }
  T& at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  const T& at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  void fill(T value) { std::fill(pixels_.begin(), pixels_.end(), value); }

  ImageView<T> view() { return {pixels_.data(), width_, height_, width_}; }
  ImageView<const T> view() const { return {pixels_.data(), width_, height_, width_}; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> pixels_;
};

// An owning RGB image (3 bytes a pixel, rows packed).
class RgbImage {
 public:
  RgbImage() = default;
  RgbImage(int width, int height)
      : width_(width), height_(height), bytes_(static_cast<std::size_t>(width) * height * 3, 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  std::uint8_t* data() { return bytes_.data(); }
  const std::uint8_t* data() const { return bytes_.data(); }
  std::uint8_t* pixel(int x, int y) { return bytes_.data() + (static_cast<std::size_t>(y) * width_ + x) * 3; }
  RgbImageView view() const { return {bytes_.data(), width_, height_, 3 * width_}; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace chromocap
