// Internal: the one place that maps a HammingKernel to the function that may run here.
#pragma once

#include "chromocap/hamming.h"
#include "simd/hamming_kernels.h"

namespace chromocap::simd {

struct HammingOps {
  HammingDistanceFn distances;
  HammingBelowFn below;
};

// The primitives of `kernel` if it is compiled into this build and the CPU runs it, else nullptr.
const HammingOps* hammingOpsFor(HammingKernel kernel);

}  // namespace chromocap::simd
