// The per-ISA Hamming distance primitives behind chromocap/hamming.h. Each one lives in its own
// folder (scalar/, x86/, arm/) and is compiled with that ISA's flags only; dispatch.cpp is the one
// place that decides which of them may run.
//
// Contract shared by every kernel: 1 <= words <= kHammingMaxWords, out[i] = popcount of
// (codes[i * words + w] XOR query[w]) summed over w, for i < n. No alignment requirement beyond
// the natural one of uint64_t. The result is exact, so every kernel matches the scalar reference
// bit for bit; tests/core/simd checks that on random data on every architecture.
//
// The ISA files must not include standard-library headers that define inline functions: an inline
// function instantiated in a TU built with -mavx512f is a weak symbol the linker may pick for the
// whole program, which would then fault on an older CPU. They use <cstddef>, <cstdint> and the
// intrinsic headers only, and keep their helpers in an anonymous namespace.
#pragma once

#include <cstddef>
#include <cstdint>

namespace chromocap::simd {

// Second primitive: positions (ascending) of the d[i] < bound, i < n <= 65536; returns their
// count. The top-K selection runs it over each block of distances with the bound as it stood at
// the start of the block, so the common case (nothing below the bound) costs one vector compare
// per 8-32 distances. Distances and bound are below 0x8000, so signed 16-bit compares are exact.
using HammingBelowFn = std::size_t (*)(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                                       std::uint16_t* positions);

using HammingDistanceFn = void (*)(const std::uint64_t* codes, std::size_t n, std::size_t words,
                                   const std::uint64_t* query, std::uint16_t* out);

void hammingDistancesScalar(const std::uint64_t* codes, std::size_t n, std::size_t words,
                            const std::uint64_t* query, std::uint16_t* out);
std::size_t hammingBelowScalar(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                          std::uint16_t* positions);

#if CHROMOCAP_SIMD_X86
void hammingDistancesSse42(const std::uint64_t* codes, std::size_t n, std::size_t words,
                           const std::uint64_t* query, std::uint16_t* out);
std::size_t hammingBelowSse42(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                          std::uint16_t* positions);
void hammingDistancesAvx2(const std::uint64_t* codes, std::size_t n, std::size_t words,
                          const std::uint64_t* query, std::uint16_t* out);
std::size_t hammingBelowAvx2(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                          std::uint16_t* positions);
void hammingDistancesAvx512(const std::uint64_t* codes, std::size_t n, std::size_t words,
                            const std::uint64_t* query, std::uint16_t* out);
std::size_t hammingBelowAvx512(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                          std::uint16_t* positions);
#endif

#if CHROMOCAP_SIMD_ARM && defined(__ARM_NEON)
void hammingDistancesNeon(const std::uint64_t* codes, std::size_t n, std::size_t words,
                          const std::uint64_t* query, std::uint16_t* out);
std::size_t hammingBelowNeon(const std::uint16_t* d, std::size_t n, std::uint16_t bound,
                          std::uint16_t* positions);
#endif

}  // namespace chromocap::simd
