// Shared test data for the Hamming kernel tests: seeded random codes and an independent
// bit-by-bit reference.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace chromocap::test {

inline std::vector<std::uint64_t> randomCodes(std::size_t n, std::size_t words, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> codes(n * words);
  for (auto& w : codes) w = rng();
  return codes;
}

// Distance by testing every bit: deliberately shares nothing with the kernels.
inline std::uint16_t bitwiseDistance(const std::uint64_t* a, const std::uint64_t* b,
                                     std::size_t words) {
  unsigned d = 0;
  for (std::size_t w = 0; w < words; ++w) {
    for (int bit = 0; bit < 64; ++bit) d += ((a[w] >> bit) & 1u) != ((b[w] >> bit) & 1u);
  }
  return static_cast<std::uint16_t>(d);
}

}  // namespace chromocap::test
