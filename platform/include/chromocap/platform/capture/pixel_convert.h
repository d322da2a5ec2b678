// Camera pixel formats to interleaved RGB888, the only layout the core reads (§6.1.2: the
// thesis' webcams deliver YUYV or MJPEG). Pure functions on caller-owned buffers: no
// allocation, so a source converts every frame into the one buffer it allocated at start-up.
#pragma once

#include "chromocap/image.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace chromocap::platform {

enum class PixelFormat { Yuyv, Mjpeg, Nv12, Grey, Rgb24, Bgr24 };

std::string_view pixelFormatName(PixelFormat format);  // "yuyv", "mjpeg", ...

// The destination of a conversion: `width` x `height` RGB888 pixels, `stride` bytes a row.
struct RgbOut {
  std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;
};

// Y'CbCr to R'G'B' uses ITU-R BT.601 with limited ("studio") range — what V4L2 reports as
// the default for YUYV/NV12 — in 8.8 fixed point, rounded, clamped to [0, 255]:
//   R = (298 (Y-16)               + 409 (V-128) + 128) >> 8
//   G = (298 (Y-16) - 100 (U-128) - 208 (V-128) + 128) >> 8
//   B = (298 (Y-16) + 516 (U-128)               + 128) >> 8
void yuvToRgbPixel(int y, int u, int v, std::uint8_t rgb[3]);

// Each returns false (and writes nothing) when `srcBytes` is too small for the frame, so a
// short buffer from a driver is a dropped frame rather than an out-of-bounds read.
// `srcStride` is the driver's bytesperline. YUYV needs an even width; NV12 even width and
// height (the chroma plane follows the luma plane at srcStride * height).
bool yuyvToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out);
bool nv12ToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out);
bool greyToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out);
bool rgb24ToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out);
bool bgr24ToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out);

// Bytes a frame needs in `format` (MJPEG: 0, it is variable).
std::size_t minimumFrameBytes(PixelFormat format, int width, int height, int stride);

}  // namespace chromocap::platform
