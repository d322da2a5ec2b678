# core/simd: kernels with a scalar reference and per-ISA variants (see docs/ARCHITECTURE.md).
