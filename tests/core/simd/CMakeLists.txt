# tests/core/simd: every Hamming kernel against the scalar reference and a brute-force top-K,
# every colour index kernel against the scalar white balance + table index.
# Part of the cross builds: run under qemu-user for aarch64 and armhf.
chromocap_add_test(NAME simd_hamming_test
  SOURCES hamming_kernels_test.cpp hamming_topk_test.cpp
  LIBS chromocap::core LABELS core simd)
chromocap_add_test(NAME simd_hamming_alloc_test
  SOURCES hamming_alloc_test.cpp
  LIBS chromocap::core chromocap_allocation_counter LABELS core simd)
chromocap_add_test(NAME simd_colour_test
  SOURCES colour_kernels_test.cpp
  LIBS chromocap::core LABELS core simd)
target_include_directories(simd_colour_test PRIVATE ${PROJECT_SOURCE_DIR}/core)
