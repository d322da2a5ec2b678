// Internal: the one place that maps a HammingKernel to the function that may run here.
#pragma once

#include "chromocap/hamming.h"
#include "simd/hamming_kernels.h"

namespace chromocap::simd {

// The distance kernel for `kernel` if it is compiled into this build and the CPU runs it,
// else nullptr.
HammingDistanceFn distanceKernelFor(HammingKernel kernel);

}  // namespace chromocap::simd
