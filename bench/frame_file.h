// The frames of a tracker_frame run as one file, so that tracker_count — core only, cross-built
// and run under qemu-user, where the simulator is not built — tracks exactly the same frames.
//
// Format: the text line "chromocap-frames 1 <width> <height> <count>\n", then <count> frames of
// width x height interleaved 8-bit RGB, rows top to bottom, no padding.
#pragma once

#include "chromocap/image.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace chromocap::bench {

// Returns false (and says why on stderr, naming the file) when the file cannot be written.
inline bool writeFrameFile(const std::string& path, std::span<const RgbImage> frames) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const int w = frames.empty() ? 0 : frames[0].width(), h = frames.empty() ? 0 : frames[0].height();
  out << "chromocap-frames 1 " << w << ' ' << h << ' ' << frames.size() << '\n';
  for (const RgbImage& f : frames) {
    if (f.width() != w || f.height() != h) {
      std::fprintf(stderr, "%s: frames of different sizes (%dx%d and %dx%d)\n", path.c_str(), w, h,
                   f.width(), f.height());
      return false;
    }
    out.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(3) * w * h);
  }
  out.close();
  if (!out) std::fprintf(stderr, "%s: cannot write\n", path.c_str());
  return static_cast<bool>(out);
}

// Reads at most maxFrames frames (all when negative). Returns false with a message naming the
// file and what is wrong with it.
inline bool readFrameFile(const std::string& path, int maxFrames, std::vector<RgbImage>& frames) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int version = 0, w = 0, h = 0;
  long count = 0;
  if (!(in >> magic >> version >> w >> h >> count) || magic != "chromocap-frames" || version != 1) {
    std::fprintf(stderr, "%s: not a chromocap-frames 1 file\n", path.c_str());
    return false;
  }
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192 || count < 0 || in.get() != '\n') {
    std::fprintf(stderr, "%s: bad header (%dx%d, %ld frames)\n", path.c_str(), w, h, count);
    return false;
  }
  const long n = maxFrames < 0 ? count : std::min<long>(count, maxFrames);
  frames.clear();
  for (long i = 0; i < n; ++i) {
    RgbImage f(w, h);
    if (!in.read(reinterpret_cast<char*>(f.data()), static_cast<std::streamsize>(3) * w * h)) {
      std::fprintf(stderr, "%s: truncated in frame %ld of %ld\n", path.c_str(), i, count);
      return false;
    }
    frames.push_back(std::move(f));
  }
  return true;
}

}  // namespace chromocap::bench
