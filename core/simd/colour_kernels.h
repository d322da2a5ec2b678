// The per-ISA white-balance-and-index primitive behind ColourClassifier (§5.3.1): for each
// pixel, W I in Q12 fixed point (WhiteBalanceQ12: round half up, saturate to 0..255) and the
// index of its bin in the 32^3 colour table (colourLutIndex). The table read itself stays
// scalar: a gather of bytes is no faster in SSE or NEON.
//
// Contract shared by every kernel: index[i] for i < n from rgb[3i..3i+2] (packed RGB, any
// alignment) and the nine row-major Q12 coefficients m, each in [-32768, 32767] (W entries
// below 8 in magnitude: the vector kernels multiply in 16 bits; colourKernelAccepts says
// whether a W qualifies, and the caller keeps the scalar path for any other). The result is
// exact integer arithmetic, so every kernel matches the scalar reference bit for bit;
// tests/core/simd/colour_kernels_test.cpp checks that on random data on every architecture.
// Same rules as hamming_kernels.h: ISA files include <cstddef>, <cstdint> and intrinsics only.
#pragma once

#include <cstddef>
#include <cstdint>

namespace chromocap::simd {

inline constexpr int kColourKernelBits = 5;  // bins per channel 2^5 = kColourLutBits
inline constexpr int kColourKernelFractionBits = 12;  // = kWhiteBalanceFractionBits

using ColourIndexFn = void (*)(const std::uint8_t* rgb, std::size_t n, const std::int32_t* m,
                               std::uint16_t* index);

void colourIndexScalar(const std::uint8_t* rgb, std::size_t n, const std::int32_t* m,
                       std::uint16_t* index);

#if CHROMOCAP_SIMD_X86
void colourIndexSse41(const std::uint8_t* rgb, std::size_t n, const std::int32_t* m,
                      std::uint16_t* index);
#endif

#if CHROMOCAP_SIMD_ARM && defined(__ARM_NEON)
void colourIndexNeon(const std::uint8_t* rgb, std::size_t n, const std::int32_t* m,
                     std::uint16_t* index);
#endif

// Whether the vector kernels take these nine coefficients (each fits in 16 bits).
bool colourKernelAccepts(const std::int32_t* m);

struct ColourKernel {
  const char* name;
  ColourIndexFn fn;
};

// The fastest kernel this build and CPU run (chosen once), and every one of them (scalar
// first; at most 3), for the tests.
ColourKernel activeColourKernel();
int availableColourKernels(ColourKernel* out);

// The kernel for a W: the active one when it accepts the coefficients, else the scalar one.
ColourIndexFn colourKernelFor(const std::int32_t* m);

// Pixels per call from the classifiers' inner loops: their index buffer lives on the stack.
inline constexpr int kColourKernelChunk = 256;

}  // namespace chromocap::simd
