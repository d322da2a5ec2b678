// The one place that decides which Hamming kernel runs. x86: every kernel is compiled (each file
// with its own -m flags) and cpuid, read once, says which may run. ARM: NEON is chosen at compile
// time when the compiler targets it (aarch64 always; armv7 with -mfpu=neon*).
#include <array>

#include "simd/dispatch.h"

namespace chromocap {
namespace simd {
namespace {

#if CHROMOCAP_SIMD_X86
struct CpuFeatures {
  bool sse42 = false;
  bool avx2 = false;
  bool avx512 = false;  // F + BW + VPOPCNTDQ, with the OS saving zmm state (libgcc checks XCR0)
};

CpuFeatures detectCpu() {
  CpuFeatures f;
  __builtin_cpu_init();
  f.sse42 = __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt");
  f.avx2 = __builtin_cpu_supports("avx2");
  f.avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512vpopcntdq");
  return f;
}

const CpuFeatures& cpu() {
  static const CpuFeatures features = detectCpu();
  return features;
}
#endif

// Fastest first; activeHammingKernel() takes the first one that is available.
constexpr std::array kPreference = {HammingKernel::Avx512Vpopcnt, HammingKernel::Avx2,
                                    HammingKernel::Neon, HammingKernel::Sse42,
                                    HammingKernel::Scalar};

}  // namespace

const HammingOps* hammingOpsFor(HammingKernel kernel) {
  static constexpr HammingOps kScalar{&hammingDistancesScalar, &hammingBelowScalar};
#if CHROMOCAP_SIMD_X86
  static constexpr HammingOps kSse42{&hammingDistancesSse42, &hammingBelowSse42};
  static constexpr HammingOps kAvx2{&hammingDistancesAvx2, &hammingBelowAvx2};
  static constexpr HammingOps kAvx512{&hammingDistancesAvx512, &hammingBelowAvx512};
#endif
#if CHROMOCAP_SIMD_ARM && defined(__ARM_NEON)
  static constexpr HammingOps kNeon{&hammingDistancesNeon, &hammingBelowNeon};
#endif
  switch (kernel) {
    case HammingKernel::Scalar: return &kScalar;
#if CHROMOCAP_SIMD_X86
    case HammingKernel::Sse42: return cpu().sse42 ? &kSse42 : nullptr;
    case HammingKernel::Avx2: return cpu().avx2 ? &kAvx2 : nullptr;
    case HammingKernel::Avx512Vpopcnt: return cpu().avx512 ? &kAvx512 : nullptr;
#endif
#if CHROMOCAP_SIMD_ARM && defined(__ARM_NEON)
    case HammingKernel::Neon: return &kNeon;
#endif
    default: return nullptr;
  }
}

}  // namespace simd

const char* kernelName(HammingKernel kernel) {
  switch (kernel) {
    case HammingKernel::Scalar: return "scalar";
    case HammingKernel::Sse42: return "sse4.2";
    case HammingKernel::Avx2: return "avx2";
    case HammingKernel::Avx512Vpopcnt: return "avx512-vpopcntdq";
    case HammingKernel::Neon: return "neon";
  }
  return "unknown";
}

HammingKernel activeHammingKernel() {
  static const HammingKernel active = [] {
    for (HammingKernel k : simd::kPreference) {
      if (simd::hammingOpsFor(k) != nullptr) return k;
    }
    return HammingKernel::Scalar;
  }();
  return active;
}

std::vector<HammingKernel> availableHammingKernels() {
  std::vector<HammingKernel> kernels;
  for (HammingKernel k : {HammingKernel::Scalar, HammingKernel::Sse42, HammingKernel::Avx2,
                          HammingKernel::Avx512Vpopcnt, HammingKernel::Neon}) {
    if (simd::hammingOpsFor(k) != nullptr) kernels.push_back(k);
  }
  return kernels;
}

std::size_t hammingDistances(HammingKernel kernel, const std::uint64_t* codes, std::size_t n,
                             std::size_t words, const std::uint64_t* query,
                             std::uint16_t* distancesOut) {
  const simd::HammingOps* ops = simd::hammingOpsFor(kernel);
  if (ops == nullptr || words == 0 || words > kHammingMaxWords) return 0;
  ops->distances(codes, n, words, query, distancesOut);
  return n;
}

}  // namespace chromocap
