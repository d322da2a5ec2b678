// Scalar helpers every kernel file shares. Everything here has internal linkage on purpose:
// each kernel file is compiled with its own -m flags, and an external inline function would
// let the linker keep, say, the AVX-512 build of it for the scalar path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace chromocap::simd {
namespace {

// Calls scan(std::integral_constant<std::size_t, W>{}) for words = W in 1..8 (a compile-time
// code length per kernel instantiation); other values do nothing.
template <typename Scan>
void withWordCount(std::size_t words, Scan&& scan) {
  switch (words) {
    case 1: return scan(std::integral_constant<std::size_t, 1>{});
    case 2: return scan(std::integral_constant<std::size_t, 2>{});
    case 3: return scan(std::integral_constant<std::size_t, 3>{});
    case 4: return scan(std::integral_constant<std::size_t, 4>{});
    case 5: return scan(std::integral_constant<std::size_t, 5>{});
    case 6: return scan(std::integral_constant<std::size_t, 6>{});
    case 7: return scan(std::integral_constant<std::size_t, 7>{});
    case 8: return scan(std::integral_constant<std::size_t, 8>{});
    default: return;
  }
}

// Appends base + the index of every set bit of mask, lowest first.
inline std::size_t emitBits(std::uint32_t mask, std::size_t base, std::uint16_t* positions,
                            std::size_t count) {
  while (mask != 0) {
    positions[count++] = static_cast<std::uint16_t>(base + static_cast<std::size_t>(__builtin_ctz(mask)));
    mask &= mask - 1;
  }
  return count;
}

}  // namespace
}  // namespace chromocap::simd
