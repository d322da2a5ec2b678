# tests/core/simd
