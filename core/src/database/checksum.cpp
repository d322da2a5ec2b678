#include "chromocap/checksum.h"

#include <array>

namespace chromocap {

namespace {

constexpr std::uint32_t kCastagnoliReflected = 0x82F63B78u;

// tables[k][b]: the CRC of byte b followed by k zero bytes (slicing-by-8).
using CrcTables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr CrcTables makeTables() {
  CrcTables t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t c = b;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? (c >> 1) ^ kCastagnoliReflected : c >> 1;
    t[0][b] = c;
  }
  for (std::size_t k = 1; k < 8; ++k)
    for (std::size_t b = 0; b < 256; ++b) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFFu];
  return t;
}

constexpr CrcTables kTables = makeTables();

std::uint32_t byteAt(const std::byte* p, std::size_t i) { return std::to_integer<std::uint32_t>(p[i]); }

}  // namespace

std::uint32_t crc32c(std::span<const std::byte> bytes, std::uint32_t previous) {
  std::uint32_t crc = ~previous;
  const std::byte* p = bytes.data();
  std::size_t n = bytes.size();
  // Bytes are combined explicitly (not loaded as a word) so the result is endian-independent.
  while (n >= 8) {
    const std::uint32_t lo =
        crc ^ (byteAt(p, 0) | byteAt(p, 1) << 8 | byteAt(p, 2) << 16 | byteAt(p, 3) << 24);
    crc = kTables[7][lo & 0xFFu] ^ kTables[6][(lo >> 8) & 0xFFu] ^ kTables[5][(lo >> 16) & 0xFFu] ^
          kTables[4][lo >> 24] ^ kTables[3][byteAt(p, 4)] ^ kTables[2][byteAt(p, 5)] ^
          kTables[1][byteAt(p, 6)] ^ kTables[0][byteAt(p, 7)];
    p += 8;
    n -= 8;
  }
  for (std::size_t i = 0; i < n; ++i) crc = (crc >> 8) ^ kTables[0][(crc ^ byteAt(p, i)) & 0xFFu];
  return ~crc;
}

std::uint64_t fnv1a64(std::span<const std::byte> bytes) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (std::byte b : bytes) {
    h ^= std::to_integer<std::uint64_t>(b);
    h *= 0x100000001B3ull;
  }
  return h;
}

}  // namespace chromocap
