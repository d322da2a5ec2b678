// The .ccrec container, version 1. All integers little-endian, no padding assumptions: the
// reader and writer go through put/get below, never through struct casts.
//
// File header, 32 bytes, then the settings text:
//   0  8  magic "CCREC\r\n\x1a"        (the \r\n\x1a catch text-mode and truncated copies)
//   8  4  version (1)
//   12 4  width     16 4 height        (pixels; every frame has this size)
//   20 4  codec (0 raw RGB888 rows packed, 1 zlib deflate of the same bytes)
//   24 4  settings length S            28 4 reserved (0)
//   32 S  settings text (UTF-8, by convention JSON)
// Frame record, at the offset the index gives:
//   0  4  tag "FRAM"   4 4 payload bytes P
//   8  8  sequence     16 8 timestamp ns
//   24 4  CRC-32 (zlib) of the payload   28 4 reserved
//   32 P  payload
// Index, after the last frame:
//   0  4  tag "INDX"   4 4 reserved   8 8N frame offsets (ascending)
// Trailer, the last 32 bytes:
//   0  8  index offset   8 8 frame count N   16 4 CRC-32 of the 8N offset bytes
//   20 4  reserved       24 8 magic "CCRECEND"
// A reader checks the trailer, then every offset against the file size, before any frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace chromocap::platform::ccrec {

inline constexpr char kMagic[8] = {'C', 'C', 'R', 'E', 'C', '\r', '\n', '\x1a'};
inline constexpr char kEndMagic[8] = {'C', 'C', 'R', 'E', 'C', 'E', 'N', 'D'};
inline constexpr char kFrameTag[4] = {'F', 'R', 'A', 'M'};
inline constexpr char kIndexTag[4] = {'I', 'N', 'D', 'X'};
inline constexpr std::uint32_t kVersion = 1;
inline constexpr std::size_t kHeaderBytes = 32;
inline constexpr std::size_t kFrameHeaderBytes = 32;
inline constexpr std::size_t kIndexHeaderBytes = 8;
inline constexpr std::size_t kTrailerBytes = 32;
inline constexpr std::uint32_t kMaxSettingsBytes = 1u << 20;
inline constexpr std::uint32_t kMaxDimension = 16384;
// width * height: 4096 x 4096 (48 MiB of RGB888). Without it a header could ask for 16384^2
// pixels (768 MiB) at open, before one frame is read (issue 10 point 9).
inline constexpr std::uint64_t kMaxFramePixels = std::uint64_t{4096} * 4096;
// Frame count: the 8N offset bytes of the index go through one zlib crc32 call (uInt length).
inline constexpr std::uint64_t kMaxFrames = std::uint64_t{1} << 28;

inline void put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void put64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline std::uint32_t get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{p[i]} << (8 * i);
  return v;
}
inline std::uint64_t get64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{p[i]} << (8 * i);
  return v;
}

}  // namespace chromocap::platform::ccrec
