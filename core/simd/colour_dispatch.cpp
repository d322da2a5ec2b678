// The one place that picks the colour index kernel (colour_kernels.h). x86: SSE4.1 when cpuid
// has it (read once). ARM: NEON when the compiler targets it (aarch64 always).
#include "simd/colour_kernels.h"

namespace chromocap::simd {
namespace {

int listKernels(ColourKernel* out) {
  int n = 0;
  out[n++] = {"scalar", &colourIndexScalar};
#if CHROMOCAP_SIMD_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("sse4.1")) out[n++] = {"sse4.1", &colourIndexSse41};
#endif
#if CHROMOCAP_SIMD_ARM && defined(__ARM_NEON)
  out[n++] = {"neon", &colourIndexNeon};
#endif
  return n;
}

}  // namespace

bool colourKernelAccepts(const std::int32_t* m) {
  for (int i = 0; i < 9; ++i) {
    if (m[i] < -32768 || m[i] > 32767) return false;
  }
  return true;
}

int availableColourKernels(ColourKernel* out) { return listKernels(out); }

ColourIndexFn colourKernelFor(const std::int32_t* m) {
  return colourKernelAccepts(m) ? activeColourKernel().fn : &colourIndexScalar;
}

ColourKernel activeColourKernel() {
  static const ColourKernel active = [] {
    ColourKernel k[3];
    const int n = listKernels(k);
    return k[n - 1];  // listed slowest first
  }();
  return active;
}

}  // namespace chromocap::simd
