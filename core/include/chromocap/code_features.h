// §4.2 learned binary codes: features and code evaluation.
//
// The features D_xyz are the per-colour distance fields of a tiny image (distance_field.h): for
// colour z and pixel (x, y), how far the nearest pixel of colour z is. We keep them squared, in
// integers, exactly as TinyDistanceField stores them (0..kDistanceCapSquared), so a stump
//
//   bit n = [D_{z_n}(x_n, y_n)^2 > T_n]
//
// stores T_n as a *squared*-distance threshold (CodeStump::threshold, 0..kDistanceCapSquared - 1;
// a threshold t means "farther than sqrt(t) tiny pixels"). Comparing squares keeps the code
// integer-only and therefore bit-identical on x86, aarch64 and armhf.
//
// Feature index = (colour - 1) * 1600 + y * 40 + x, the index into TinyDistanceField::squared.
#pragma once

#include "chromocap/database.h"
#include "chromocap/database_writer.h"
#include "chromocap/distance_field.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace chromocap {

inline constexpr std::uint32_t kCodeFeatureCount = kColourCount * kTinyPixels;  // 16000
inline constexpr std::size_t kMaxCodeBits = 512;                                  // kHammingMaxWords

// 64-bit words of a code of `bits` bits.
constexpr std::size_t codeWords(std::size_t bits) { return (bits + 63) / 64; }

// Writes the code of one image: codeWords(stumps.size()) words to codeOut, bit n = stump n
// (bit n % 64 of word n / 64, the database_format.h row layout on little-endian targets),
// trailing bits zero. Allocation-free. stumps.size() must be <= kMaxCodeBits and each feature
// < kCodeFeatureCount (asserted: the database parser and the trainer guarantee it).
void computeCode(const TinyDistanceField& field, std::span<const CodeStump> stumps,
                 std::uint64_t* codeOut);

// The stumps stored in a database (empty when it has no codes). Allocates; call at start-up.
std::vector<CodeStump> databaseStumps(const DatabaseView& database);

}  // namespace chromocap
