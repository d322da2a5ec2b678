// Shared by the code tests: fixed pseudo-random stumps (a portable generator, so the golden
// values hold on every architecture) and a synthetic database carrying codes.
#pragma once

#include "../database/database_test_support.h"

#include "chromocap/code_features.h"
#include "chromocap/distance_field.h"

#include <memory>
#include <vector>

namespace chromocap::testing {

inline std::uint64_t splitMix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline std::vector<CodeStump> fixedStumps(std::size_t bits, std::uint64_t seed) {
  std::vector<CodeStump> stumps(bits);
  for (auto& s : stumps) {
    s.feature = static_cast<std::uint16_t>(splitMix(seed) % kCodeFeatureCount);
    s.threshold = static_cast<std::int32_t>(splitMix(seed) % kDistanceCapSquared);
  }
  return stumps;
}

// Every entry's code, rows of codeWords(bits) * 8 bytes, little-endian words.
inline std::vector<std::byte> codeRows(const std::vector<TinyImage>& images,
                                       const std::vector<CodeStump>& stumps) {
  const std::size_t words = codeWords(stumps.size());
  std::vector<std::byte> rows(images.size() * words * 8);
  auto field = std::make_unique<TinyDistanceField>();
  std::vector<std::uint64_t> code(words);
  for (std::size_t i = 0; i < images.size(); ++i) {
    computeDistanceField(images[i], *field);
    computeCode(*field, stumps, code.data());
    for (std::size_t b = 0; b < words * 8; ++b)
      rows[i * words * 8 + b] = static_cast<std::byte>((code[b / 8] >> (8 * (b % 8))) & 0xFF);
  }
  return rows;
}

// `n` synthetic entries with `bits`-bit codes from fixedStumps (0 bits: no codes).
inline std::vector<std::byte> syntheticDatabase(std::uint32_t n, std::size_t bits) {
  DatabaseWriter w(testMetadata());
  std::vector<TinyImage> images;
  for (std::uint32_t i = 0; i < n; ++i) {
    const DatabaseEntry e = syntheticEntry(i);
    EXPECT_TRUE(w.add(e).isOk());
    images.push_back(e.tiny);
  }
  if (bits > 0) {
    const auto stumps = fixedStumps(bits, 42);
    EXPECT_TRUE(w.setCodes(stumps, codeWords(bits) * 8, codeRows(images, stumps)).isOk());
  }
  return serialised(w);
}

}  // namespace chromocap::testing
