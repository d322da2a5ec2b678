// Hamming scan with exact top-K selection over binary codes (thesis §4.2: the lookup compresses
// every database entry into a short code whose Hamming distance preserves the neighbourhoods of
// the image distance, scans all codes, and re-ranks the best few hundred exactly).
//
// Code layout: code i occupies the `words` 64-bit words codes[i * words .. i * words + words - 1]
// (B = 64 * words bits at most, B <= 512, so 1 <= words <= 8). Bits past the code length must be
// zero in both the codes and the query. The kernels accept any 8-byte-aligned address; the
// database stores the code block 64-byte aligned so that the scan streams whole cache lines.
//
// Every kernel returns exactly the same output as the scalar reference: distances are exact
// integers, and the top-K is a total order (distance ascending, then index ascending), so there
// are no ties left for a kernel to resolve differently.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace chromocap {

inline constexpr std::size_t kHammingMaxWords = 8;    // 512 bits
inline constexpr std::size_t kHammingMaxK = 1024;

struct HammingCandidate {
  std::uint32_t index;     // row in the code block
  std::uint32_t distance;  // Hamming distance to the query, 0..64*words
};

enum class HammingKernel { Scalar, Sse42, Avx2, Avx512Vpopcnt, Neon };

// Stable, human-readable name ("scalar", "sse4.2", "avx2", "avx512-vpopcntdq", "neon").
const char* kernelName(HammingKernel kernel);

// The kernel hammingTopK() uses: chosen once, at first use (x86: from cpuid, the fastest the CPU
// runs; ARM: NEON when the compiler targets it, else scalar).
HammingKernel activeHammingKernel();

// Every kernel compiled into this build that the CPU can run, scalar first. For tests and
// benchmarks that compare kernels.
std::vector<HammingKernel> availableHammingKernels();

// Scans all n codes against `query` and writes the min(k, n, kHammingMaxK) smallest distances to
// `out`, sorted by distance ascending and, among equal distances, by index ascending. Returns the
// number written. `out` must have room for that many. Returns 0 when words is 0 or above
// kHammingMaxWords, or when n does not fit the 32-bit index.
//
// No heap allocation: the selection state (about 30 KB) lives on the caller's stack. Safe to call
// from several threads at once.
std::size_t hammingTopK(const std::uint64_t* codes, std::size_t n, std::size_t words,
                        const std::uint64_t* query, std::size_t k, HammingCandidate* out);

// As hammingTopK() with one kernel forced. Returns 0 (writes nothing) if `kernel` is not in
// availableHammingKernels().
std::size_t hammingTopKWith(HammingKernel kernel, const std::uint64_t* codes, std::size_t n,
                            std::size_t words, const std::uint64_t* query, std::size_t k,
                            HammingCandidate* out);

// The raw scan: distancesOut[i] = popcount(codes[i] XOR query) for every i < n. Returns n, or 0
// (writes nothing) when the kernel is not available here or words is outside 1..kHammingMaxWords.
std::size_t hammingDistances(HammingKernel kernel, const std::uint64_t* codes, std::size_t n,
                             std::size_t words, const std::uint64_t* query,
                             std::uint16_t* distancesOut);

}  // namespace chromocap
