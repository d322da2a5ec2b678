#include "chromocap/platform/capture/pixel_convert.h"

#include <algorithm>
#include <cstring>

namespace chromocap::platform {

namespace {

std::uint8_t clamp8(int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }

bool shapeOk(const RgbOut& out, int srcStride, int minStride) {
  return out.data != nullptr && out.width > 0 && out.height > 0 && out.stride >= 3 * out.width &&
         srcStride >= minStride;
}

std::size_t planeBytes(int stride, int rows, int lastRowBytes) {
  return rows <= 0 ? 0
                   : static_cast<std::size_t>(stride) * static_cast<std::size_t>(rows - 1) +
                         static_cast<std::size_t>(lastRowBytes);
}

}  // namespace

std::string_view pixelFormatName(PixelFormat format) {
  switch (format) {
    case PixelFormat::Yuyv: return "yuyv";
    case PixelFormat::Mjpeg: return "mjpeg";
    case PixelFormat::Nv12: return "nv12";
    case PixelFormat::Grey: return "grey";
    case PixelFormat::Rgb24: return "rgb24";
    case PixelFormat::Bgr24: return "bgr24";
  }
  return "?";
}

void yuvToRgbPixel(int y, int u, int v, std::uint8_t rgb[3]) {
  const int c = 298 * (y - 16) + 128;
  const int d = u - 128;
  const int e = v - 128;
  rgb[0] = clamp8((c + 409 * e) >> 8);
  rgb[1] = clamp8((c - 100 * d - 208 * e) >> 8);
  rgb[2] = clamp8((c + 516 * d) >> 8);
}

std::size_t minimumFrameBytes(PixelFormat format, int width, int height, int stride) {
  switch (format) {
    case PixelFormat::Yuyv: return planeBytes(stride, height, 2 * width);
    case PixelFormat::Nv12:
      return static_cast<std::size_t>(stride) * static_cast<std::size_t>(height) +
             planeBytes(stride, height / 2, width);
    case PixelFormat::Grey: return planeBytes(stride, height, width);
    case PixelFormat::Rgb24:
    case PixelFormat::Bgr24: return planeBytes(stride, height, 3 * width);
    case PixelFormat::Mjpeg: return 0;
  }
  return 0;
}

// Each YUYV macropixel (Y0 U Y1 V) covers two pixels that share the chroma.
bool yuyvToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out) {
  if (!shapeOk(out, srcStride, 2 * out.width) || out.width % 2 != 0) return false;
  if (srcBytes < minimumFrameBytes(PixelFormat::Yuyv, out.width, out.height, srcStride)) return false;
  for (int y = 0; y < out.height; ++y) {
    const std::uint8_t* s = src + static_cast<std::size_t>(y) * srcStride;
    std::uint8_t* d = out.data + static_cast<std::size_t>(y) * out.stride;
    for (int x = 0; x < out.width; x += 2, s += 4, d += 6) {
      yuvToRgbPixel(s[0], s[1], s[3], d);
      yuvToRgbPixel(s[2], s[1], s[3], d + 3);
    }
  }
  return true;
}

// NV12: full-resolution Y plane, then a half-resolution plane of interleaved U,V pairs.
bool nv12ToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out) {
  if (!shapeOk(out, srcStride, out.width) || out.width % 2 != 0 || out.height % 2 != 0) return false;
  if (srcBytes < minimumFrameBytes(PixelFormat::Nv12, out.width, out.height, srcStride)) return false;
  const std::uint8_t* chroma = src + static_cast<std::size_t>(srcStride) * out.height;
  for (int y = 0; y < out.height; ++y) {
    const std::uint8_t* luma = src + static_cast<std::size_t>(y) * srcStride;
    const std::uint8_t* uv = chroma + static_cast<std::size_t>(y / 2) * srcStride;
    std::uint8_t* d = out.data + static_cast<std::size_t>(y) * out.stride;
    for (int x = 0; x < out.width; ++x, d += 3)
      yuvToRgbPixel(luma[x], uv[x & ~1], uv[x | 1], d);
  }
  return true;
}

bool greyToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out) {
  if (!shapeOk(out, srcStride, out.width)) return false;
  if (srcBytes < minimumFrameBytes(PixelFormat::Grey, out.width, out.height, srcStride)) return false;
  for (int y = 0; y < out.height; ++y) {
    const std::uint8_t* s = src + static_cast<std::size_t>(y) * srcStride;
    std::uint8_t* d = out.data + static_cast<std::size_t>(y) * out.stride;
    for (int x = 0; x < out.width; ++x, d += 3) d[0] = d[1] = d[2] = s[x];
  }
  return true;
}

bool rgb24ToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out) {
  if (!shapeOk(out, srcStride, 3 * out.width)) return false;
  if (srcBytes < minimumFrameBytes(PixelFormat::Rgb24, out.width, out.height, srcStride)) return false;
  for (int y = 0; y < out.height; ++y)
    std::memcpy(out.data + static_cast<std::size_t>(y) * out.stride,
                src + static_cast<std::size_t>(y) * srcStride, static_cast<std::size_t>(3 * out.width));
  return true;
}

bool bgr24ToRgb(const std::uint8_t* src, std::size_t srcBytes, int srcStride, const RgbOut& out) {
  if (!shapeOk(out, srcStride, 3 * out.width)) return false;
  if (srcBytes < minimumFrameBytes(PixelFormat::Bgr24, out.width, out.height, srcStride)) return false;
  for (int y = 0; y < out.height; ++y) {
    const std::uint8_t* s = src + static_cast<std::size_t>(y) * srcStride;
    std::uint8_t* d = out.data + static_cast<std::size_t>(y) * out.stride;
    for (int x = 0; x < out.width; ++x, s += 3, d += 3) {
      d[0] = s[2];
      d[1] = s[1];
      d[2] = s[0];
    }
  }
  return true;
}

}  // namespace chromocap::platform
