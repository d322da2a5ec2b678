// Little-endian encoding by bytes: the file decodes the same on any host, and no struct is
// ever reinterpreted from the buffer (no alignment or aliasing assumptions).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace chromocap::detail {

template <typename U>
U getLe(const std::byte* p) {
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(std::to_integer<U>(p[i]) << (8 * i));
  return v;
}

template <typename U>
void putLe(std::byte* p, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i) p[i] = static_cast<std::byte>((v >> (8 * i)) & 0xFFu);
}

inline std::uint16_t getU16(const std::byte* p) { return getLe<std::uint16_t>(p); }
inline std::uint32_t getU32(const std::byte* p) { return getLe<std::uint32_t>(p); }
inline std::uint64_t getU64(const std::byte* p) { return getLe<std::uint64_t>(p); }
inline std::int16_t getS16(const std::byte* p) { return static_cast<std::int16_t>(getU16(p)); }
inline std::int32_t getS32(const std::byte* p) { return static_cast<std::int32_t>(getU32(p)); }
inline float getF32(const std::byte* p) { return std::bit_cast<float>(getU32(p)); }
inline double getF64(const std::byte* p) { return std::bit_cast<double>(getU64(p)); }

inline void putU16(std::byte* p, std::uint16_t v) { putLe(p, v); }
inline void putU32(std::byte* p, std::uint32_t v) { putLe(p, v); }
inline void putU64(std::byte* p, std::uint64_t v) { putLe(p, v); }
inline void putS16(std::byte* p, std::int16_t v) { putU16(p, static_cast<std::uint16_t>(v)); }
inline void putS32(std::byte* p, std::int32_t v) { putU32(p, static_cast<std::uint32_t>(v)); }
inline void putF32(std::byte* p, float v) { putU32(p, std::bit_cast<std::uint32_t>(v)); }
inline void putF64(std::byte* p, double v) { putU64(p, std::bit_cast<std::uint64_t>(v)); }

// Grows `out` by n zero bytes and returns a pointer to them.
inline std::byte* grow(std::vector<std::byte>& out, std::size_t n) {
  const std::size_t at = out.size();
  out.resize(at + n);
  return out.data() + at;
}

constexpr std::uint64_t roundUp(std::uint64_t v, std::uint64_t multiple) {
  return (v + multiple - 1) / multiple * multiple;
}

}  // namespace chromocap::detail
