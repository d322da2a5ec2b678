// MJPEG decoding: a good frame decodes to the encoded picture; truncated, corrupted and
// garbage frames are refused with a message and never crash.
#include "chromocap/platform/capture/mjpeg_decoder.h"

#include "chromocap/io.h"

#include <gtest/gtest.h>
#include <turbojpeg.h>

#include <cstdlib>
#include <random>
#include <vector>

namespace chromocap::platform {
namespace {

constexpr int kW = 64, kH = 48;

// A smooth test picture (JPEG keeps it within a few levels) encoded at quality 95.
std::vector<std::uint8_t> picture() {
  std::vector<std::uint8_t> rgb(kW * kH * 3);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      std::uint8_t* p = &rgb[(y * kW + x) * 3];
      p[0] = static_cast<std::uint8_t>(x * 4);
      p[1] = static_cast<std::uint8_t>(y * 5);
      p[2] = 200;
    }
  return rgb;
}

std::vector<std::uint8_t> encode(const std::vector<std::uint8_t>& rgb) {
  tjhandle tj = tjInitCompress();
  unsigned char* jpeg = nullptr;
  unsigned long size = 0;
  EXPECT_EQ(tjCompress2(tj, rgb.data(), kW, kW * 3, kH, TJPF_RGB, &jpeg, &size, TJSAMP_444, 95, 0), 0);
  std::vector<std::uint8_t> out(jpeg, jpeg + size);
  tjFree(jpeg);
  tjDestroy(tj);
  return out;
}

struct Target {
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(kW * kH * 3, 0);
  RgbOut out() { return {pixels.data(), kW, kH, kW * 3}; }
};

TEST(MjpegDecoder, DecodesAGoodFrameCloseToTheOriginal) {
  ASSERT_TRUE(MjpegDecoder::available());
  const auto original = picture();
  const auto jpeg = encode(original);
  MjpegDecoder decoder;
  Target t;
  ASSERT_EQ(decoder.decode(jpeg.data(), jpeg.size(), t.out()), 0) << decoder.lastError();
  int worst = 0;
  for (std::size_t i = 0; i < original.size(); ++i) worst = std::max(worst, std::abs(original[i] - t.pixels[i]));
  EXPECT_LE(worst, 8);
}

TEST(MjpegDecoder, RefusesTruncatedFrames) {
  const auto jpeg = encode(picture());
  MjpegDecoder decoder;
  Target t;
  for (std::size_t keep : {jpeg.size() - 2, jpeg.size() / 2, std::size_t{200}, std::size_t{4}}) {
    EXPECT_EQ(decoder.decode(jpeg.data(), keep, t.out()), kErrInvalid) << "kept " << keep;
    EXPECT_FALSE(decoder.lastError().empty());
  }
  // The decoder is still usable after errors.
  EXPECT_EQ(decoder.decode(jpeg.data(), jpeg.size(), t.out()), 0) << decoder.lastError();
}

TEST(MjpegDecoder, RefusesGarbageAndWrongSizes) {
  MjpegDecoder decoder;
  Target t;
  std::vector<std::uint8_t> garbage(4096);
  std::mt19937 rng(7);
  for (auto& b : garbage) b = static_cast<std::uint8_t>(rng());
  EXPECT_EQ(decoder.decode(garbage.data(), garbage.size(), t.out()), kErrInvalid);
  EXPECT_NE(decoder.lastError().find("start marker"), std::string::npos);
  garbage[0] = 0xFF;
  garbage[1] = 0xD8;  // a JPEG start followed by noise
  EXPECT_EQ(decoder.decode(garbage.data(), garbage.size(), t.out()), kErrInvalid);
  EXPECT_EQ(decoder.decode(garbage.data(), 0, t.out()), kErrInvalid);
  const auto jpeg = encode(picture());
  std::vector<std::uint8_t> small(32 * 24 * 3);
  EXPECT_EQ(decoder.decode(jpeg.data(), jpeg.size(), {small.data(), 32, 24, 96}), kErrInvalid);
  EXPECT_NE(decoder.lastError().find("expected 32x24"), std::string::npos) << decoder.lastError();
}

TEST(MjpegDecoder, SurvivesCorruptedEntropyData) {
  const auto good = encode(picture());
  MjpegDecoder decoder;
  Target t;
  std::mt19937 rng(11);
  int refused = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto bad = good;
    // Flip bytes after the headers (the last third holds entropy-coded data).
    for (int k = 0; k < 8; ++k) bad[bad.size() / 3 + rng() % (bad.size() * 2 / 3 - 2)] ^= 0xFF;
    if (decoder.decode(bad.data(), bad.size(), t.out()) != 0) ++refused;
  }
  // Not every corruption is detectable (JPEG has no checksum); the point is no crash, and
  // most are caught.
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace chromocap::platform
