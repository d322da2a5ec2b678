// arm64_raw_frames PNG_DIR OUT_DIR: the end-to-end test's PNG frames as raw 8-bit RGB (rows top
// to bottom, no padding: V4L2's RGB24, "RGB3"), one file per frame in name order, for the arm64
// guest, which streams them into vivid's HDMI output with Debian's v4l2-ctl (the guest has no
// chromocap test programs, only the packages). Prints "WIDTHxHEIGHT COUNT".
#include "chromocap/platform/png_file.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 3) {
    std::fprintf(stderr, "usage: arm64_raw_frames PNG_DIR OUT_DIR\n");
    return 2;
  }
  std::vector<fs::path> pngs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(argv[1], ec))
    if (e.path().extension() == ".png") pngs.push_back(e.path());
  if (ec || pngs.empty()) {
    std::fprintf(stderr, "arm64_raw_frames: no PNG frames in %s\n", argv[1]);
    return 1;
  }
  std::sort(pngs.begin(), pngs.end());
  fs::create_directories(argv[2], ec);
  int width = 0, height = 0;
  for (std::size_t i = 0; i < pngs.size(); ++i) {
    auto img = chromocap::platform::readPng(pngs[i]);
    if (!img) {
      std::fprintf(stderr, "arm64_raw_frames: %s\n", img.message().c_str());
      return 1;
    }
    const chromocap::RgbImageView v = img.value().view();
    if (i == 0) width = v.width, height = v.height;
    if (v.width != width || v.height != height) {
      std::fprintf(stderr, "arm64_raw_frames: %s is %dx%d, the first frame %dx%d\n", pngs[i].c_str(), v.width,
                   v.height, width, height);
      return 1;
    }
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03zu.rgb", i);
    const fs::path out = fs::path(argv[2]) / name;
    std::FILE* f = std::fopen(out.c_str(), "wb");
    bool ok = f != nullptr;
    for (int y = 0; ok && y < height; ++y)
      ok = std::fwrite(v.row(y), 3, static_cast<std::size_t>(width), f) == static_cast<std::size_t>(width);
    if (f && std::fclose(f) != 0) ok = false;
    if (!ok) {
      std::fprintf(stderr, "arm64_raw_frames: cannot write %s\n", out.c_str());
      return 1;
    }
  }
  std::printf("%dx%d %zu\n", width, height, pngs.size());
  return 0;
}
